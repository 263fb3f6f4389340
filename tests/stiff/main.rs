//! The stiff integrator (`flexgear::solver::stiff`): closed forms,
//! invariants and the advance API ([`solver`]), and no allocation while
//! stepping ([`no_allocation`]), on the test problems of [`problems`].

mod no_allocation;
mod problems;
mod solver;

fmi2_testing::install_counting_allocator!();
