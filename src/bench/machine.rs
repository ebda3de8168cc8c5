//! The machine a figure was measured on, named so that runs on different
//! hosts can be told apart.

/// The CPU model and the number of hardware threads.
#[must_use]
pub fn machine() -> String {
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    machine_from_cpuinfo(
        &std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default(),
        threads,
    )
}

/// The machine line from the text of `/proc/cpuinfo`: the model name, then
/// the family, model and stepping numbers where given (a virtual machine may
/// name only "Xeon Processor"; the numbers tell its hosts apart, such as
/// family 6, model 85 for a Skylake or Cascade Lake server core), then the
/// thread count. Without a model name, the architecture.
#[must_use]
pub fn machine_from_cpuinfo(cpuinfo: &str, threads: usize) -> String {
    let field = |key: &str| {
        cpuinfo
            .lines()
            .find(|l| l.split(':').next().is_some_and(|k| k.trim() == key))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_string())
            .filter(|v| !v.is_empty())
    };
    let name = field("model name").unwrap_or_else(|| std::env::consts::ARCH.to_string());
    let ids = match (field("cpu family"), field("model"), field("stepping")) {
        (Some(f), Some(m), Some(s)) => format!(" (family {f}, model {m}, stepping {s})"),
        _ => String::new(),
    };
    let plural = if threads == 1 { "" } else { "s" };
    format!("{name}{ids}, {threads} hardware thread{plural}")
}
