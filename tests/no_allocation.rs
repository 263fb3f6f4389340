//! Stepping allocates nothing: a counting global allocator around
//! `advance_to` and `outputs`.

use flexgear::model::Params;
use flexgear::simulation::Simulation;

use fmi2_testing::counting_allocator::allocations;

fmi2_testing::install_counting_allocator!();

#[test]
fn stepping_and_outputs_allocate_nothing() {
    for nonlinear in [true, false] {
        let params = Params {
            nonlinear,
            ..Params::default()
        };
        let mut sim = Simulation::new(params, 0.0).unwrap();
        let before = allocations();
        let mut checksum = 0.0;
        for k in 1..=2000 {
            sim.advance_to(k as f64 * 1e-3).unwrap();
            checksum += sim.outputs().unwrap().roll;
        }
        let after = allocations();
        assert!(checksum.is_finite());
        assert_eq!(
            after - before,
            0,
            "allocations while stepping (nonlinear = {nonlinear})"
        );
    }
}
