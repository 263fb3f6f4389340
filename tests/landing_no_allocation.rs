//! The landing plant's right-hand side and outputs allocate nothing: a
//! counting global allocator around many evaluations (N = 20 joints per
//! leg, the size the scratch space is planned for, and the PRB 3R chain).
//!
//! The allocator counts per thread, so the test harness's own threads
//! cannot disturb the count.

use flexgear::landing::params::ChainKind;
use flexgear::landing::{LandingParams, LandingPlant};
use flexgear::solver::stiff::StiffSystem;

use fmi2_testing::counting_allocator::allocations;

fmi2_testing::install_counting_allocator!();

#[test]
fn rhs_and_outputs_allocate_nothing() {
    for (kind, joints) in [(ChainKind::Prb3R, 10), (ChainKind::Uniform, 20)] {
        let mut params = LandingParams::default();
        params.chain.kind = kind;
        params.chain.joints = joints;
        params.init.clearance = 0.0;
        let mut plant = LandingPlant::new(&params).unwrap();
        plant.engaged_at = Some(0.0);
        let mut y = plant.initial_state(0.0);
        y[1] -= 1e-3; // a foot in the deck: contact and friction run too
        let mut dy = vec![0.0; y.len()];
        let probe = allocations();
        drop(std::hint::black_box(vec![0u8; 16]));
        assert!(allocations() > probe, "the counter counts");
        let before = allocations();
        let mut checksum = 0.0;
        for k in 0..1000 {
            let t = k as f64 * 1e-4;
            plant.rhs(t, &y, &mut dy).unwrap();
            checksum += dy[1] + plant.outputs(t, &y).unwrap().energy_total;
            plant.accept(t, &y);
        }
        let after = allocations();
        assert!(checksum.is_finite());
        assert_eq!(
            after - before,
            0,
            "{kind:?}: {} allocations",
            after - before
        );
    }
}
