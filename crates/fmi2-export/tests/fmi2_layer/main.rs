//! In-process tests of the generic FMI 2.0 Co-Simulation layer
//! (`fmi2-export`) with the `Probe` test model, calling the generic entry
//! functions exactly as the exported `fmi2*` symbols do.

use fmi2_testing::session;

mod probe;

mod fmu_state;
mod logging;
mod state_machine;
mod values;
