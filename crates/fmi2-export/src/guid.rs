//! The GUID of an FMU: a hash of its whole interface.
//!
//! FMI 2.0.4 §2.2.1 asks that the `guid` change whenever the model
//! description changes in a way that matters to the binary. Here it is the
//! SHA-256 (FIPS 180-4) of a canonical text rendering of the [`ModelInfo`]
//! (identity, units, enumerations, log categories, default experiment,
//! capability flags and every variable attribute, descriptions excluded),
//! shown as `{8-4-4-4-12}` hex digits. Floats are rendered by their IEEE-754
//! bit patterns and strings with Rust escaping, so the text — and the GUID — is
//! the same on every build and machine.

use std::fmt::Write as _;
use std::sync::{Mutex, PoisonError};

use sha2::{Digest, Sha256};

use super::variable::{Kind, ModelInfo, Start};

/// The GUID of `info`, e.g. `{1b4f0e98-...}`.
pub fn guid(info: &ModelInfo) -> String {
    let digest = Sha256::digest(canonical_rendering(info).as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The GUID of a description that lives as long as the program (a model's
/// [`Table::info`](crate::Table::info)), hashed on the first call only:
/// `fmi2Instantiate` and the FMU-state codec compare against it on every
/// call, and hashing the landing FMU's 200-odd variables costs about 1.5
/// million instructions, a third of a millisecond. Keyed by the
/// description's address, which a `'static` value never gives up; the few
/// models of a program leak one string each.
pub fn static_guid(info: &'static ModelInfo) -> &'static str {
    static KNOWN: Mutex<Vec<(usize, &'static str)>> = Mutex::new(Vec::new());
    let address = std::ptr::from_ref(info) as usize;
    // A panic while the list was held cannot leave a wrong entry: an entry
    // is pushed whole, after its hash.
    let mut known = KNOWN.lock().unwrap_or_else(PoisonError::into_inner);
    if let Some(&(_, cached)) = known.iter().find(|(a, _)| *a == address) {
        return cached;
    }
    let computed: &'static str = Box::leak(guid(info).into_boxed_str());
    known.push((address, computed));
    computed
}

/// A float as its bit pattern (exact, no formatting choices).
fn real(x: f64) -> String {
    format!("{:016x}", x.to_bits())
}

fn opt_real(x: Option<f64>) -> String {
    x.map_or_else(|| "-".to_owned(), real)
}

/// The text the GUID hashes: one line per item, fields in a fixed order.
pub fn canonical_rendering(info: &ModelInfo) -> String {
    let mut s = String::new();
    // Writing to a String cannot fail; the `let _` keeps that explicit.
    let _ = writeln!(
        s,
        "fmi 2.0 cs {:?} {:?} {:?}",
        info.model_name, info.model_identifier, info.version
    );
    for unit in info.used_units() {
        let b = &unit.base;
        let _ = writeln!(
            s,
            "unit {:?} kg{} m{} s{} A{} K{} mol{} cd{} rad{} f{} o{}",
            unit.name,
            b.kg,
            b.m,
            b.s,
            b.a,
            b.k,
            b.mol,
            b.cd,
            b.rad,
            real(b.factor),
            real(b.offset)
        );
        for d in unit.display_units {
            let _ = writeln!(
                s,
                " display {:?} f{} o{}",
                d.name,
                real(d.factor),
                real(d.offset)
            );
        }
    }
    for e in info.enumerations {
        let _ = writeln!(s, "enumeration {:?}", e.name);
        for item in e.items {
            let _ = writeln!(s, " item {:?}", item.name);
        }
    }
    for c in info.log_categories {
        let _ = writeln!(s, "log {:?}", c.name);
    }
    let d = &info.default_experiment;
    let _ = writeln!(
        s,
        "experiment {} {} {} {}",
        real(d.start_time),
        real(d.stop_time),
        real(d.step_size),
        opt_real(d.tolerance)
    );
    let _ = writeln!(s, "capabilities {:?}", info.capabilities);
    for v in info.variables {
        let _ = write!(
            s,
            "var {} {:?} {:?} {:?} {:?} ",
            v.vr, v.name, v.causality, v.variability, v.initial
        );
        match v.kind {
            Kind::Real {
                unit,
                display_unit,
                min,
                max,
                derivative_of,
            } => {
                let _ = write!(
                    s,
                    "Real {unit:?} {display_unit:?} {} {} {derivative_of:?}",
                    opt_real(min),
                    opt_real(max)
                );
            }
            Kind::Integer { min, max } => {
                let _ = write!(s, "Integer {min:?} {max:?}");
            }
            Kind::Boolean => s.push_str("Boolean"),
            Kind::String => s.push_str("String"),
            Kind::Enumeration { type_name } => {
                let _ = write!(s, "Enumeration {type_name:?}");
            }
        }
        let _ = match v.start {
            None => writeln!(s, " start -"),
            Some(Start::Real(x)) => writeln!(s, " start {}", real(x)),
            Some(Start::Integer(i)) | Some(Start::Enumeration(i)) => writeln!(s, " start {i}"),
            Some(Start::Boolean(b)) => writeln!(s, " start {b}"),
            Some(Start::String(t)) => writeln!(s, " start {t:?}"),
        };
    }
    s
}
