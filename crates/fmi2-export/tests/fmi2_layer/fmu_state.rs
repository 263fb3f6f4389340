//! FMU state: get/set, serialize/deserialize into a fresh instance with
//! identical continuation, refusal of corrupted or foreign bytes, reset.

use fmi2_export::entry as e;
use fmi2_export::types::*;

use super::probe::*;

/// A few steps with changing input and derivative, returning `out.real`
/// after each (bit patterns, so "identical" means bit-for-bit).
fn continue_run(s: &Session, t0: f64, steps: u32) -> Vec<u64> {
    let h = 0.01;
    (0..steps)
        .map(|n| {
            let t = t0 + f64::from(n) * h;
            assert_eq!(s.set_real(IN_REAL, (3.0 * t).sin()), fmi2Status::Ok);
            assert_eq!(
                unsafe {
                    e::set_real_input_derivatives::<Probe>(
                        s.c,
                        &IN_REAL,
                        1,
                        &1,
                        &(3.0 * (3.0 * t).cos()),
                    )
                },
                fmi2Status::Ok
            );
            assert_eq!(s.step(t, h), fmi2Status::Ok);
            s.get_real(OUT_REAL).1.to_bits()
        })
        .collect()
}

fn advanced_session() -> (Session, f64) {
    let s = Session::initialized();
    assert_eq!(s.set_real(P_TUNABLE, 0.75), fmi2Status::Ok);
    continue_run(&s, 0.0, 30);
    (s, 30.0 * 0.01)
}

#[test]
fn get_and_set_state_continue_bit_for_bit() {
    let (s, t) = advanced_session();
    let (status, saved) = s.get_state();
    assert_eq!(status, fmi2Status::Ok);
    let first = continue_run(&s, t, 20);
    assert_eq!(s.set_state(saved), fmi2Status::Ok);
    let second = continue_run(&s, t, 20);
    assert_eq!(first, second);
    // Saving into an existing state updates it in place.
    let mut slot = saved;
    assert_eq!(
        unsafe { e::get_fmu_state::<Probe>(s.c, &mut slot) },
        fmi2Status::Ok
    );
    assert_eq!(slot, saved);
    assert_eq!(s.free_state(saved), fmi2Status::Ok);
}

#[test]
fn serialized_state_restores_in_a_fresh_instance() {
    let (s, t) = advanced_session();
    let (_, saved) = s.get_state();
    let bytes = s.serialize(saved);
    let original = continue_run(&s, t, 20);

    let fresh = Session::new(); // never initialized, different everything
    let (status, state) = fresh.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok, "{:?}", fresh.logged());
    assert_eq!(fresh.set_state(state), fmi2Status::Ok);
    assert_eq!(fresh.get_real(P_TUNABLE), (fmi2Status::Ok, 0.75));
    assert_eq!(continue_run(&fresh, t, 20), original);
    // Serializing the deserialized state gives the same bytes.
    assert_eq!(fresh.serialize(state), bytes);
    fresh.free_state(state);
    s.free_state(saved);
}

#[test]
fn corrupted_truncated_or_padded_bytes_are_refused() {
    let (s, _) = advanced_session();
    let (_, saved) = s.get_state();
    let bytes = s.serialize(saved);
    let target = Session::initialized();
    let mut refused = 0;
    for i in 0..bytes.len() {
        for flip in [0x01u8, 0x80] {
            let mut bad = bytes.clone();
            bad[i] ^= flip;
            let (status, state) = target.deserialize(&bad);
            assert_eq!(
                status,
                fmi2Status::Error,
                "flip {flip:#x} at byte {i} accepted"
            );
            assert!(state.is_null());
            refused += 1;
        }
    }
    for len in 0..bytes.len() {
        let (status, _) = target.deserialize(&bytes[..len]);
        assert_eq!(status, fmi2Status::Error, "truncated to {len} accepted");
        refused += 1;
    }
    let mut padded = bytes.clone();
    padded.push(0);
    assert_eq!(target.deserialize(&padded).0, fmi2Status::Error);
    assert_eq!(refused, 3 * bytes.len());
    let messages: Vec<String> = target.logged().into_iter().map(|r| r.message).collect();
    assert!(messages
        .iter()
        .all(|m| m.starts_with("fmi2DeSerializeFMUstate: ")));
    assert!(messages.iter().any(|m| m.contains("corrupted: CRC-32")));
    assert!(messages.iter().any(|m| m.contains("truncated or padded")));
    s.free_state(saved);
}

/// Bytes with a valid frame and checksum but another FMU's GUID.
#[test]
fn bytes_of_another_fmu_are_refused() {
    let (s, _) = advanced_session();
    let (_, saved) = s.get_state();
    let mut bytes = s.serialize(saved);
    let guid = fmi2_export::guid::guid(<Probe as fmi2_export::Table>::info());
    let at = bytes
        .windows(guid.len())
        .position(|w| w == guid.as_bytes())
        .expect("guid in bytes");
    bytes[at + 1] = if bytes[at + 1] == b'0' { b'1' } else { b'0' };
    let body = bytes.len() - 4;
    let crc = crc32fast::hash(&bytes[..body]);
    bytes[body..].copy_from_slice(&crc.to_le_bytes());
    let target = Session::initialized();
    assert_eq!(target.deserialize(&bytes).0, fmi2Status::Error);
    assert!(
        target
            .last_error()
            .contains("serialized FMU state belongs to Probe {"),
        "{:?}",
        target.logged()
    );
    s.free_state(saved);
}

#[test]
fn serialize_checks_the_buffer_size() {
    let (s, _) = advanced_session();
    let (_, saved) = s.get_state();
    let n = s.serialize(saved).len();
    let mut buffer = vec![0u8; n - 1];
    assert_eq!(
        unsafe { e::serialize_fmu_state::<Probe>(s.c, saved, buffer.as_mut_ptr().cast(), n - 1) },
        fmi2Status::Error
    );
    assert_eq!(
        s.last_error(),
        format!("fmi2SerializeFMUstate: size = {} but the serialized state has {n} bytes (see fmi2SerializedFMUstateSize)", n - 1)
    );
    s.free_state(saved);
}

#[test]
fn reset_returns_to_start_values_and_reproduces_a_fresh_run() {
    let s = Session::new();
    assert_eq!(s.set_real(P_FIXED, 7.0), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    let first = continue_run(&s, 0.0, 25);
    assert_eq!(s.reset(), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(
        s.get_real(P_FIXED),
        (fmi2Status::Ok, 2.0),
        "start value again"
    );
    assert_eq!(s.get_real(OUT_REAL), (fmi2Status::Ok, 0.0));
    assert_eq!(s.set_real(P_FIXED, 7.0), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    assert_eq!(continue_run(&s, 0.0, 25), first);
}
