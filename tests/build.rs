//! Compiles the C shim that gives the FMI host a real C-variadic logger callback.

fn main() {
    println!("cargo:rerun-if-changed=csrc/logger_shim.c");
    cc::Build::new()
        .file("csrc/logger_shim.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("fmihost_logger_shim");
}
