//! The checked-in C header `include/fmu.h` is what cbindgen generates from the
//! exports (rewrite it with `BLESS=1`), and `tests/c/fmi2_signatures.c`,
//! which assigns every export to its function-pointer type from the FMI 2.0
//! standard, compiles against it with gcc, warnings as errors.

use std::path::Path;
use std::process::Command;

fn generate() -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(dir.join("src/fmi2/types.rs"))
        .with_src(dir.join("src/fmi2/exports.rs"))
        .generate()
        .expect("cbindgen generates the header");
    let mut out = Vec::new();
    bindings.write(&mut out);
    String::from_utf8(out).expect("utf-8 header")
}

#[test]
fn header_is_up_to_date() {
    let header = Path::new(env!("CARGO_MANIFEST_DIR")).join("include/fmu.h");
    let generated = generate();
    if std::env::var_os("BLESS").is_some() {
        std::fs::create_dir_all(header.parent().unwrap()).unwrap();
        std::fs::write(&header, &generated).unwrap();
        return;
    }
    let checked_in = std::fs::read_to_string(&header).unwrap_or_default();
    assert!(
        checked_in == generated,
        "{} is stale; regenerate with `BLESS=1 cargo test -p fmu --test c_header`",
        header.display()
    );
    let names = [
        "GetTypesPlatform",
        "GetVersion",
        "SetDebugLogging",
        "Instantiate",
        "FreeInstance",
        "SetupExperiment",
        "EnterInitializationMode",
        "ExitInitializationMode",
        "Terminate",
        "Reset",
        "GetReal",
        "GetInteger",
        "GetBoolean",
        "GetString",
        "SetReal",
        "SetInteger",
        "SetBoolean",
        "SetString",
        "GetFMUstate",
        "SetFMUstate",
        "FreeFMUstate",
        "SerializedFMUstateSize",
        "SerializeFMUstate",
        "DeSerializeFMUstate",
        "GetDirectionalDerivative",
        "SetRealInputDerivatives",
        "GetRealOutputDerivatives",
        "DoStep",
        "CancelStep",
        "GetStatus",
        "GetRealStatus",
        "GetIntegerStatus",
        "GetBooleanStatus",
        "GetStringStatus",
    ];
    for n in names {
        assert!(
            generated.contains(&format!("fmi2{n}(")),
            "fmi2{n} is not declared"
        );
    }
}

#[test]
fn every_export_has_the_standard_signature() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let obj = std::env::temp_dir().join(format!("fmi2_signatures_{}.o", std::process::id()));
    let out = Command::new("gcc")
        .args([
            "-std=c11",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic-errors",
            "-c",
        ])
        .arg("-I")
        .arg(dir.join("include"))
        .arg(dir.join("tests/c/fmi2_signatures.c"))
        .arg("-o")
        .arg(&obj)
        .output()
        .expect("gcc must be installed");
    let _ = std::fs::remove_file(&obj);
    assert!(
        out.status.success(),
        "fmi2_signatures.c does not compile against include/fmu.h:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
