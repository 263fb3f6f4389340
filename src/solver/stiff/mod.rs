//! The stiff integrator of the landing model (interface; the method is in
//! progress). A first-order system `y' = f(t, y)` of a dimension known only at
//! run time (the legs' joint count is a parameter), integrated with error
//! control to exact end times, allocating nothing while stepping.

/// A first-order system `y' = f(t, y)` for the stiff integrator.
///
/// The dimension is fixed for the life of the system; every slice passed in
/// has that length. Implementations keep whatever scratch space they need
/// inside `self` (allocated once, at construction), so that `rhs` and
/// `jacobian` never allocate.
pub trait StiffSystem {
    /// What the right-hand side can fail with (a singular mass matrix, ...).
    type Error;

    /// `n`, the number of states.
    fn dimension(&self) -> usize;

    /// `dy = f(t, y)`.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error>;

    /// Writes `∂f/∂y` at `(t, y)` into `jacobian` (row-major, `n × n`:
    /// entry `(i, j)` at `i * n + j`) and returns `Ok(true)`; the default
    /// returns `Ok(false)`, and the integrator then forms the Jacobian by
    /// finite differences of [`StiffSystem::rhs`].
    fn jacobian(&mut self, t: f64, y: &[f64], jacobian: &mut [f64]) -> Result<bool, Self::Error> {
        let _ = (t, y, jacobian);
        Ok(false)
    }
}
