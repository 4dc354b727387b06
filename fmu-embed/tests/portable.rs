//! The embedded library as it ships, inside the six FMUs `fmu_pack::pack_all`
//! writes: at most 4 MiB, exporting only `fmi2*` functions, needing no glibc
//! symbol above 2.17 (when it was built portable), and loadable by a user who is
//! not root after a plain `unzip`.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The oldest glibc the portable build targets.
const GLIBC_MAX: (u32, u32) = (2, 17);

fn fresh(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fmu-embed-portable-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The six FMUs `wmr pack` writes, packed once with the embedded library.
fn six_fmus() -> &'static [PathBuf] {
    static FMUS: std::sync::OnceLock<Vec<PathBuf>> = std::sync::OnceLock::new();
    FMUS.get_or_init(|| {
        let lib = fmu_embed::library().expect("built inside the workspace, so embedded");
        let fmus = fmu_pack::write_packed_fmus(&fresh("fmus"), &lib).unwrap();
        assert_eq!(fmus.len(), 6, "{fmus:?}");
        fmus
    })
}

/// The binary of each FMU, extracted to `<dir>/<Model>.so`.
fn binaries(tag: &str) -> Vec<PathBuf> {
    let dir = fresh(tag);
    six_fmus()
        .iter()
        .map(|fmu| {
            let model = fmu.file_stem().unwrap().to_string_lossy().into_owned();
            let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
            let mut e = z
                .by_name(&format!("binaries/linux64/{model}.so"))
                .unwrap_or_else(|_| panic!("{} has no linux64 binary", fmu.display()));
            let out = dir.join(format!("{model}.so"));
            std::io::copy(&mut e, &mut std::fs::File::create(&out).unwrap()).unwrap();
            out
        })
        .collect()
}

fn run(cmd: &str, args: &[&str], file: &Path) -> String {
    let out = Command::new(cmd)
        .args(args)
        .arg(file)
        .output()
        .unwrap_or_else(|e| panic!("{cmd} (binutils) is needed for this test: {e}"));
    assert!(
        out.status.success(),
        "{cmd} {args:?} {}: {out:?}",
        file.display()
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Every `GLIBC_x.y[.z]` version named in `objdump -T` output, as (x, y).
fn glibc_versions(dynamic_symbols: &str) -> Vec<(u32, u32)> {
    let mut v: Vec<(u32, u32)> = dynamic_symbols
        .split(|c: char| c.is_whitespace() || c == '(' || c == ')')
        .filter_map(|w| w.strip_prefix("GLIBC_"))
        .filter_map(|ver| {
            let mut it = ver.split('.').map(str::parse::<u32>);
            Some((it.next()?.ok()?, it.next()?.ok()?))
        })
        .collect();
    v.sort_unstable();
    v.dedup();
    v
}

#[test]
fn glibc_versions_are_read_from_objdump_lines() {
    let text = "0000000000000000      DF *UND*  0000000000000000 (GLIBC_2.2.5) memcpy\n\
                0000000000000000      DF *UND*  0000000000000000  GLIBC_2.34  __libc_start_main\n\
                0000000000000000  w   D  *UND*  0000000000000000  Base        __gmon_start__";
    assert_eq!(glibc_versions(text), vec![(2, 2), (2, 34)]);
}

#[test]
#[cfg_attr(
    not(fmu_portable),
    ignore = "the embedded library was built against this machine's glibc: put cargo-zigbuild and \
              a zig (pip install cargo-zigbuild) on PATH and rebuild (scripts/setup.sh does)"
)]
fn every_fmu_binary_needs_glibc_2_17_at_most() {
    for so in binaries("glibc") {
        let versions = glibc_versions(&run("objdump", &["-T"], &so));
        assert!(
            !versions.is_empty(),
            "{}: no GLIBC_ symbol versions read",
            so.display()
        );
        let newest = versions.last().copied().unwrap();
        assert!(
            newest <= GLIBC_MAX,
            "{} needs GLIBC_{}.{} (> {}.{}): {versions:?}",
            so.display(),
            newest.0,
            newest.1,
            GLIBC_MAX.0,
            GLIBC_MAX.1
        );
    }
}

#[test]
fn every_fmu_binary_is_stripped_small_and_exports_only_fmi2_functions() {
    for so in binaries("exports") {
        let size = std::fs::metadata(&so).unwrap().len();
        assert!(size <= 4 << 20, "{}: {size} bytes > 4 MiB", so.display());
        let syms = run("nm", &["-D", "--defined-only"], &so);
        let names: Vec<&str> = syms
            .lines()
            .filter_map(|l| l.split_whitespace().nth(2))
            .collect();
        assert!(names.len() >= 30, "{}: only {names:?}", so.display());
        let foreign: Vec<&&str> = names.iter().filter(|n| !n.starts_with("fmi2")).collect();
        assert!(foreign.is_empty(), "{} exports {foreign:?}", so.display());
        // Stripped: no static symbol table left.
        let sections = run("objdump", &["-h"], &so);
        assert!(
            !sections.contains(".symtab"),
            "{} is not stripped",
            so.display()
        );
        assert!(
            !sections.contains(".debug_info"),
            "{} has debug info",
            so.display()
        );
    }
}

/// The user every unprivileged test runs as (`nobody`).
const NOBODY: &str = "65534";

fn as_nobody(args: &[&str]) -> std::process::Output {
    Command::new("setpriv")
        .args([
            &format!("--reuid={NOBODY}"),
            &format!("--regid={NOBODY}"),
            "--clear-groups",
        ])
        .args(args)
        .output()
        .expect("setpriv runs")
}

#[test]
fn a_user_who_is_not_root_unzips_and_loads_all_six_fmus() {
    let root = Command::new("id")
        .arg("-u")
        .output()
        .map(|o| o.stdout == b"0\n");
    let tools = ["setpriv", "unzip"].iter().all(|t| {
        Command::new("sh")
            .args(["-c", &format!("command -v {t}")])
            .output()
            .is_ok_and(|o| o.status.success())
    });
    if root.ok() != Some(true) || !tools {
        eprintln!(
            "SKIPPED a_user_who_is_not_root_unzips_and_loads_all_six_fmus: needs root (to drop to uid \
             {NOBODY}) and setpriv and unzip on PATH"
        );
        return;
    }
    let dir = fresh("nobody");
    let fmus = six_fmus();
    let work = dir.join("unpacked");
    std::fs::create_dir(&work).unwrap();
    std::os::unix::fs::chown(&work, Some(65534), Some(65534)).unwrap();
    // Any python3 that nobody can run: the system one, not a per-user shim.
    let python = ["/usr/bin/python3", "/usr/local/bin/python3"]
        .into_iter()
        .find(|p| Path::new(p).is_file())
        .unwrap_or("python3");
    let loader = "import ctypes, sys\n\
                  lib = ctypes.CDLL(sys.argv[1])\n\
                  lib.fmi2GetVersion.restype = ctypes.c_char_p\n\
                  print(lib.fmi2GetVersion().decode())";
    for fmu in fmus {
        let model = fmu.file_stem().unwrap().to_string_lossy().into_owned();
        let into = work.join(&model);
        let out = as_nobody(&[
            "unzip",
            "-q",
            &fmu.to_string_lossy(),
            "-d",
            &into.to_string_lossy(),
        ]);
        assert!(out.status.success(), "nobody cannot unzip {model}: {out:?}");
        let so = into.join("binaries/linux64").join(format!("{model}.so"));
        let out = as_nobody(&[python, "-c", loader, &so.to_string_lossy()]);
        assert!(
            out.status.success() && out.stdout == b"2.0\n",
            "nobody cannot load {}: {out:?}",
            so.display()
        );
    }
}
