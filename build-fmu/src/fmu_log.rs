//! The FMU's own log lines on stderr.
//!
//! The importer ([`crate::importer`]) records the warnings and errors the
//! FMU sends through its `logger` callback; this prints them, so a refused
//! call or a failed step shows the FMU's reason next to build-fmu's error.

use fmi2_export::types::fmi2Status;
use fmi2_testing::log_capture::LogRecord;

/// One stderr line per record: `build-fmu: FMU <instance> <status> [<category>]: <message>`.
pub fn print(records: &[LogRecord]) {
    for record in records {
        eprintln!("{}", line(record));
    }
}

fn line(record: &LogRecord) -> String {
    let status = match record.status {
        fmi2Status::Ok => "ok",
        fmi2Status::Warning => "warning",
        fmi2Status::Discard => "discard",
        fmi2Status::Error => "error",
        fmi2Status::Fatal => "fatal",
        fmi2Status::Pending => "pending",
    };
    format!(
        "build-fmu: FMU {} {status} [{}]: {}",
        record.instance_name, record.category, record.message
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_names_the_instance_status_and_category() {
        let record = LogRecord {
            instance_name: "build-fmu".into(),
            status: fmi2Status::Discard,
            category: "logStatusDiscard".into(),
            message: "step refused".into(),
        };
        assert_eq!(
            line(&record),
            "build-fmu: FMU build-fmu discard [logStatusDiscard]: step refused"
        );
    }
}
