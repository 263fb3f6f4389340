//! Warnings a model raises while it runs, each sent to the importer once per
//! instance.
//!
//! A model names its causes (a leg yields, a deflection leaves the range its
//! beam model is good for, ...) as [`Cause`]s and reports them from
//! [`Fmi2Model::check_validity`](crate::Fmi2Model::check_validity), which
//! the layer calls after a successful `fmi2ExitInitializationMode` and after
//! every completed `fmi2DoStep`. The layer logs the first report of each
//! cause with status `fmi2Warning` in category
//! [`LOG_STATUS_WARNING`] and ignores its later reports, however many steps
//! stay past the limit. Warnings are sent whether or not debug logging is
//! on: FMI 2.0.4 §2.1.3 expects the message of an `fmi2Warning` to have
//! been shown to the user, without the "if the FMU was called in debug mode
//! (loggingOn = fmi2True)" it attaches to `fmi2Discard` (which this layer
//! sends always too). `fmi2Reset` re-arms every cause; `fmi2SetFMUstate` does
//! not (the user of this instance has been told).
//!
//! **Status.** The call that logged a warning returns `fmi2Warning`, every
//! other call `fmi2OK`; the step itself is complete either way. FMI 2.0.4
//! §2.1.3 defines `fmi2Warning` as "things are not quite right, but the
//! computation can continue; function logger was called in the model and it
//! is expected that this function has shown the prepared information
//! message to the user", so the status and the logged message belong
//! together: a master that does not show log messages still learns from
//! the status that one was sent, and a master that treats `fmi2Warning` as
//! `fmi2OK` (FMPy, PyFMI, this project's `build-fmu` importer: the standard
//! lets the computation continue) runs on unchanged. Returning `fmi2OK`
//! after logging a warning would hide it from the first kind.
//!
//! **No allocation in the steady case.** A check that finds nothing, or a
//! cause already reported, costs a comparison: [`Warnings::warn`] takes the
//! message as [`fmt::Arguments`], which are formatted (and allocate) only
//! when the message is sent, once per cause.

use std::fmt;

use super::logger::{Logger, LOG_STATUS_WARNING};
use super::types::fmi2Status;

/// One cause of warning of a model: an index below [`Cause::LIMIT`] in the
/// model's own list (the model defines them as constants).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Cause(u8);

impl Cause {
    /// How many causes a model may have.
    pub const LIMIT: u8 = 64;

    /// Cause number `index`; panics at compile time (in a `const`) or at
    /// run time for `index >= 64`.
    pub const fn new(index: u8) -> Cause {
        assert!(
            index < Cause::LIMIT,
            "a model has at most 64 warning causes"
        );
        Cause(index)
    }

    fn bit(self) -> u64 {
        1 << self.0
    }
}

/// The causes one instance has reported since `fmi2Instantiate` or the last
/// `fmi2Reset`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Reported(u64);

impl Reported {
    /// Whether `cause` has been reported.
    pub fn contains(self, cause: Cause) -> bool {
        self.0 & cause.bit() != 0
    }

    /// Every cause re-armed (`fmi2Reset`).
    pub fn clear(&mut self) {
        self.0 = 0;
    }
}

/// What a model's validity check reports to: sends each cause once.
pub struct Warnings<'a> {
    logger: &'a Logger,
    reported: &'a mut Reported,
    /// The FMI function the check runs in, for the message.
    function: &'static str,
    /// The simulation time of the check \[s\].
    time: f64,
    /// Whether this check sent a message.
    sent: bool,
}

impl<'a> Warnings<'a> {
    /// The reporter of one check in `function` at `time`, logging through
    /// `logger` the causes not yet in `reported`.
    pub fn new(
        logger: &'a Logger,
        reported: &'a mut Reported,
        function: &'static str,
        time: f64,
    ) -> Self {
        Warnings {
            logger,
            reported,
            function,
            time,
            sent: false,
        }
    }

    /// Whether `cause` is still to be reported: a model may skip work it
    /// needs only for a cause's message once the cause is reported.
    pub fn pending(&self, cause: Cause) -> bool {
        !self.reported.contains(cause)
    }

    /// Whether every cause in `causes` has been reported.
    pub fn all_reported(&self, causes: &[Cause]) -> bool {
        causes.iter().all(|&c| self.reported.contains(c))
    }

    /// Reports `cause` with `message`: logged as
    /// `"<function> at t = <time> s: <message>"` (the time rounded to the
    /// nanosecond) with status `fmi2Warning`
    /// in `logStatusWarning` the first time, ignored afterwards.
    pub fn warn(&mut self, cause: Cause, message: fmt::Arguments<'_>) {
        if self.reported.contains(cause) {
            return;
        }
        self.reported.0 |= cause.bit();
        self.sent = true;
        // The time to the nanosecond, so `0.051000000000000004` reads `0.051`.
        let time = (self.time * 1e9).round() / 1e9;
        self.logger.log(
            fmi2Status::Warning,
            LOG_STATUS_WARNING,
            format_args!("{} at t = {time} s: {message}", self.function),
        );
    }

    /// Whether this check sent a message (its call then returns
    /// `fmi2Warning`).
    pub fn sent(&self) -> bool {
        self.sent
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn causes_are_reported_once_until_cleared() {
        let logger = Logger::new(None, std::ptr::null_mut(), c"t".to_owned(), &[], false);
        let mut reported = Reported::default();
        let (a, b) = (Cause::new(0), Cause::new(63));
        let mut w = Warnings::new(&logger, &mut reported, "fmi2DoStep", 1.0);
        assert!(w.pending(a) && w.pending(b));
        w.warn(a, format_args!("first"));
        assert!(w.sent());
        assert!(!w.pending(a) && w.pending(b));
        assert!(!w.all_reported(&[a, b]));
        let mut w = Warnings::new(&logger, &mut reported, "fmi2DoStep", 2.0);
        w.warn(a, format_args!("again"));
        assert!(!w.sent(), "a reported cause is not sent again");
        w.warn(b, format_args!("other"));
        assert!(w.sent() && w.all_reported(&[a, b]));
        reported.clear();
        assert!(!reported.contains(a) && !reported.contains(b));
    }
}
