//! Builds the `fmu` crate's cdylib (`libfmu.so`) with a cargo of its own and
//! hands its path to `src/lib.rs`, which embeds the bytes with `include_bytes!`.
//!
//! The library is always built with the release profile, stripped, into
//! `<target>/fmu-lib/` (shared by every profile, by clippy and by tests, so it is
//! built once per source change). When `cargo-zigbuild` is on PATH and it can
//! find a zig (see [`zig_found`]: `CARGO_ZIGBUILD_ZIG_PATH`, `python3 -m ziglang`
//! as the `ziglang` package from PyPI provides it, or `zig` on PATH) it is built
//! against glibc 2.17 (`x86_64-unknown-linux-gnu.2.17`), so the FMUs load on old
//! distributions; otherwise against the build machine's glibc, and the crate
//! says so (`fmu_embed::PORTABLE`). `WMR_NO_ZIG=1` forces the plain build.
//!
//! `WMR_FMU_LIB=<file>` at build time embeds that file instead. When neither the
//! `fmu` sources nor that variable can be found (a copy of this crate on its
//! own), nothing is embedded and `fmu_embed::library()` returns an error that
//! names what is missing and where it was looked for.

use std::env;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The target triple with a glibc version suffix, for cargo-zigbuild.
const PORTABLE_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

fn main() {
    println!("cargo::rustc-check-cfg=cfg(fmu_embedded)");
    println!("cargo::rustc-check-cfg=cfg(fmu_portable)");
    println!("cargo::rerun-if-env-changed=WMR_FMU_LIB");
    println!("cargo::rerun-if-env-changed=WMR_NO_ZIG");
    for var in [
        "PATH",
        "CARGO_ZIGBUILD_ZIG_PATH",
        "CARGO_ZIGBUILD_PYTHON_PATH",
    ] {
        println!("cargo::rerun-if-env-changed={var}");
    }
    let out_dir = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let manifest = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let workspace = manifest.parent().map(Path::to_path_buf).unwrap_or_default();

    if let Some(given) = env::var_os("WMR_FMU_LIB") {
        let given = PathBuf::from(given);
        println!("cargo::rerun-if-changed={}", given.display());
        if !given.is_file() {
            panic!("WMR_FMU_LIB={} is not a file", given.display());
        }
        embed(&given, "given by WMR_FMU_LIB", false);
        return;
    }

    let fmu_manifest = workspace.join("fmu").join("Cargo.toml");
    if !fmu_manifest.is_file() {
        println!(
            "cargo::rustc-env=FMU_EMBED_MISSING=the fmu crate's sources (looked for {}) and WMR_FMU_LIB (not set)",
            fmu_manifest.display()
        );
        println!(
            "cargo::warning=no FMI runtime library is embedded: {} is missing and WMR_FMU_LIB is not set; `wmr pack` and `fcl export-fmu` will fail",
            fmu_manifest.display()
        );
        return;
    }
    for dir in [
        "fmu",
        "fuzzy-dsl",
        "robot",
        "rules",
        "Cargo.toml",
        "Cargo.lock",
    ] {
        let p = workspace.join(dir);
        if p.exists() {
            println!("cargo::rerun-if-changed={}", p.display());
        }
    }

    let target_dir = shared_target_dir(&out_dir).join("fmu-lib");
    let zig = env::var_os("WMR_NO_ZIG").is_none() && on_path("cargo-zigbuild") && zig_found();
    let cargo = env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = Command::new(cargo);
    if zig {
        cmd.args(["zigbuild", "--target", PORTABLE_TARGET]);
    } else {
        cmd.arg("build");
    }
    cmd.args(["--release", "--lib", "-p", "fmu", "--manifest-path"])
        .arg(workspace.join("Cargo.toml"))
        .arg("--target-dir")
        .arg(&target_dir)
        // The FMU binary ships: no debug info, symbols stripped.
        .env("CARGO_PROFILE_RELEASE_DEBUG", "0")
        .env("CARGO_PROFILE_RELEASE_STRIP", "symbols");
    // What the outer cargo set for this build script must not leak into the
    // inner build: a wrapper (clippy's driver), flags meant for another target,
    // or the outer target directory.
    for var in [
        "RUSTC_WORKSPACE_WRAPPER",
        "CARGO_ENCODED_RUSTFLAGS",
        "CARGO_TARGET_DIR",
        "CARGO_BUILD_TARGET",
        "CLIPPY_ARGS",
        "CARGO_PRIMARY_PACKAGE",
    ] {
        cmd.env_remove(var);
    }
    let status = cmd
        .status()
        .unwrap_or_else(|e| panic!("cannot run cargo to build the fmu library: {e}"));
    if !status.success() {
        panic!("building the fmu library (cargo -p fmu --lib) failed: {status}");
    }
    let built = if zig {
        target_dir.join(PORTABLE_TARGET.trim_end_matches(".2.17"))
    } else {
        target_dir
    }
    .join("release")
    .join("libfmu.so");
    let what = if zig {
        "built against glibc 2.17 with cargo-zigbuild"
    } else {
        "built against this machine's glibc (cargo-zigbuild or a zig for it is not on PATH)"
    };
    embed(&built, what, zig);
}

/// Copies `lib` into OUT_DIR and tells `src/lib.rs` where it is.
fn embed(lib: &Path, how: &str, portable: bool) {
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("OUT_DIR")).join("libfmu.so");
    std::fs::copy(lib, &out)
        .unwrap_or_else(|e| panic!("cannot copy {} to {}: {e}", lib.display(), out.display()));
    println!("cargo::rustc-cfg=fmu_embedded");
    println!("cargo::rustc-env=FMU_EMBED_PATH={}", out.display());
    println!("cargo::rustc-env=FMU_EMBED_HOW={how}");
    if portable {
        println!("cargo::rustc-cfg=fmu_portable");
    }
}

/// `<target>` from `<target>/<profile>/build/<pkg>-<hash>/out`: the inner build
/// then lives beside the outer one and is shared by every profile.
fn shared_target_dir(out_dir: &Path) -> PathBuf {
    out_dir
        .ancestors()
        .find(|p| p.file_name().is_some_and(|n| n == "build"))
        .and_then(|build| build.parent())
        .and_then(|profile| profile.parent())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| out_dir.to_path_buf())
}

/// Whether cargo-zigbuild will find a zig, looked for as it does: the
/// `CARGO_ZIGBUILD_ZIG_PATH` file, the `ziglang` Python package
/// (`$CARGO_ZIGBUILD_PYTHON_PATH -m ziglang`, default `python3`), or `zig` on PATH.
fn zig_found() -> bool {
    if env::var_os("CARGO_ZIGBUILD_ZIG_PATH").is_some_and(|p| Path::new(&p).is_file()) {
        return true;
    }
    let python = env::var_os("CARGO_ZIGBUILD_PYTHON_PATH").unwrap_or_else(|| "python3".into());
    let ziglang = Command::new(python)
        .args(["-m", "ziglang", "version"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    ziglang || on_path("zig")
}

fn on_path(tool: &str) -> bool {
    env::var_os("PATH").is_some_and(|paths| {
        env::split_paths(&paths).any(|dir| {
            let p = dir.join(tool);
            p.is_file()
                && std::fs::metadata(&p).is_ok_and(|m| {
                    use std::os::unix::fs::PermissionsExt;
                    m.permissions().mode() & 0o111 != 0
                })
        })
    })
}
