//! Errors with the class that decides the command's exit code.

/// What went wrong, as scripts see it through the exit code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// Bad input: the command line, the scenario (file, names, types, values) or a start
    /// value an FMU rejects (at `fmi2Set*` or at the end of initialization): exit code 2.
    Scenario,
    /// An FMU is missing, cannot be imported or does not fit its role: exit code 3.
    Fmu,
    /// An FMU failed while the run was stepping (an error, or a discard the retries could
    /// not recover): exit code 5.
    Run,
    /// The regression check against the committed baseline failed: exit code 4.
    Regression,
    /// Files could not be read or written: exit code 1.
    Io,
}

impl ErrorKind {
    pub fn exit_code(self) -> u8 {
        match self {
            ErrorKind::Io => 1,
            ErrorKind::Scenario => 2,
            ErrorKind::Fmu => 3,
            ErrorKind::Regression => 4,
            ErrorKind::Run => 5,
        }
    }

    /// What the class is called in the command's error message.
    pub fn label(self) -> &'static str {
        match self {
            ErrorKind::Io => "input/output error",
            ErrorKind::Scenario => "bad input",
            ErrorKind::Fmu => "FMU problem",
            ErrorKind::Regression => "regression check failed",
            ErrorKind::Run => "run failed",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct HarnessError {
    pub kind: ErrorKind,
    pub message: String,
}

impl HarnessError {
    pub fn scenario(message: impl Into<String>) -> Self {
        HarnessError { kind: ErrorKind::Scenario, message: message.into() }
    }
    pub fn fmu(message: impl Into<String>) -> Self {
        HarnessError { kind: ErrorKind::Fmu, message: message.into() }
    }
    pub fn run(message: impl Into<String>) -> Self {
        HarnessError { kind: ErrorKind::Run, message: message.into() }
    }
    pub fn io(message: impl Into<String>) -> Self {
        HarnessError { kind: ErrorKind::Io, message: message.into() }
    }
    pub fn regression(message: impl Into<String>) -> Self {
        HarnessError { kind: ErrorKind::Regression, message: message.into() }
    }
}

impl std::fmt::Display for HarnessError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for HarnessError {}
