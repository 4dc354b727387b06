//! Finds the workspace's built tools and packs the six FMUs once per test binary.

use crate::archive::{self, UnpackedFmu};
use crate::instance::LoadedFmu;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, Mutex, OnceLock};

/// The six models `wmr pack` writes, by file stem.
pub const MODELS: [&str; 6] = [
    "Robot",
    "Kinematics",
    "DistanceSensor",
    "PositionDirection",
    "FuzzyController",
    "Formation",
];

/// The workspace root (the parent of this crate).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ has a parent")
        .to_owned()
}

/// The cargo profile directory (`target/<profile>`) the running executable was built in:
/// the directory itself for a binary, its parent for a test in `deps/`.
pub fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let dir = exe.parent().expect("exe has a directory");
    if dir.file_name().is_some_and(|n| n == "deps") {
        dir.parent().expect("deps has a parent").to_owned()
    } else {
        dir.to_owned()
    }
}

/// The `wmr` binary of the same build (`target/<profile>/wmr`), or `$WMR_BIN`.
///
/// Panics with instructions when it has not been built.
pub fn wmr_binary() -> PathBuf {
    if let Some(path) = std::env::var_os("WMR_BIN") {
        return PathBuf::from(path);
    }
    let path = profile_dir().join("wmr");
    assert!(
        path.is_file(),
        "{} is missing: build the workspace first (`cargo build --release --workspace`, \
         which scripts/test.sh does before `cargo test`)",
        path.display()
    );
    path
}

/// A scratch directory for this test executable under the profile directory, emptied
/// on first use (so nothing accumulates in /tmp across runs).
pub fn scratch_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let exe = std::env::current_exe().expect("current_exe");
        let stem = exe
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "fmihost".into());
        let dir = profile_dir().join("fmihost-scratch").join(stem);
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create scratch dir");
        dir
    })
}

/// A fingerprint of the build that `wmr pack` packages: the `wmr` binary and every
/// `libfmu.so` it may pick up, by path, size and modification time.
fn build_fingerprint(wmr: &Path) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    let dir = profile_dir();
    for file in [
        wmr.to_owned(),
        dir.join("libfmu.so"),
        dir.join("deps").join("libfmu.so"),
    ] {
        file.hash(&mut h);
        if let Ok(meta) = std::fs::metadata(&file) {
            meta.len().hash(&mut h);
            meta.modified().ok().hash(&mut h);
        }
    }
    std::env::var_os("WMR_FMU_LIB").hash(&mut h);
    h.finish()
}

/// Runs `wmr pack --out DIR` and returns DIR. The result is shared by every test
/// executable of the same build (cargo runs them one after another), keyed by
/// `build_fingerprint`, so a rebuilt `wmr` or `libfmu.so` is always repacked.
pub fn packed_dir() -> &'static Path {
    static PACKED: OnceLock<PathBuf> = OnceLock::new();
    PACKED.get_or_init(|| {
        let wmr = wmr_binary();
        let root = profile_dir().join("fmihost-packed");
        let key = format!("{:016x}", build_fingerprint(&wmr));
        let done = root.join(&key);
        if done.join(".complete").is_file() {
            return done;
        }
        let _ = std::fs::create_dir_all(&root);
        if let Ok(entries) = std::fs::read_dir(&root) {
            for e in entries.flatten() {
                // Keep this build's result and other processes' packings in progress.
                if !e.file_name().to_string_lossy().ends_with(key.as_str()) {
                    let _ = std::fs::remove_dir_all(e.path());
                }
            }
        }
        let out = root.join(format!("tmp-{}-{key}", std::process::id()));
        let _ = std::fs::remove_dir_all(&out);
        let result = Command::new(&wmr)
            .arg("pack")
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap_or_else(|e| panic!("cannot run {}: {e}", wmr.display()));
        assert!(
            result.status.success(),
            "`{} pack --out {}` failed ({}):\n{}{}",
            wmr.display(),
            out.display(),
            result.status,
            String::from_utf8_lossy(&result.stdout),
            String::from_utf8_lossy(&result.stderr)
        );
        std::fs::write(out.join(".complete"), b"").expect("mark packing complete");
        // Publish atomically; if another process won the race, use its copy.
        if std::fs::rename(&out, &done).is_err() {
            let _ = std::fs::remove_dir_all(&out);
            assert!(
                done.join(".complete").is_file(),
                "cannot publish {}",
                done.display()
            );
        }
        done
    })
}

/// The packed `.fmu` of `model`.
pub fn fmu_path(model: &str) -> PathBuf {
    let path = packed_dir().join(format!("{model}.fmu"));
    assert!(
        path.is_file(),
        "`wmr pack` did not write {}",
        path.display()
    );
    path
}

/// `model` unpacked into a fresh directory named `tag` (for tests that need their own copy).
pub fn unpack_fresh(model: &str, tag: &str) -> UnpackedFmu {
    let dest = scratch_dir().join(format!("{model}-{tag}"));
    archive::unpack(&fmu_path(model), &dest)
        .unwrap_or_else(|e| panic!("unpacking {model}.fmu: {e}"))
}

/// `model` unpacked and loaded, once per test executable.
pub fn loaded(model: &str) -> Arc<LoadedFmu> {
    static CACHE: OnceLock<Mutex<HashMap<String, Arc<LoadedFmu>>>> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    let mut map = cache
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    if let Some(fmu) = map.get(model) {
        return Arc::clone(fmu);
    }
    let unpacked = unpack_fresh(model, "shared");
    let fmu = LoadedFmu::load(unpacked).unwrap_or_else(|e| panic!("loading {model}: {e}"));
    map.insert(model.to_owned(), Arc::clone(&fmu));
    fmu
}

/// The Python that has fmpy: `$WMR_PYTHON`, else `<workspace>/.venv/bin/python`.
pub fn python() -> PathBuf {
    let path = std::env::var_os("WMR_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join(".venv/bin/python"));
    assert!(
        path.is_file(),
        "{} is missing: run `bash scripts/setup.sh`",
        path.display()
    );
    path
}

/// `valgrind` on PATH, or a panic that says how to install it.
pub fn valgrind() -> PathBuf {
    let found = std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|p| p.join("valgrind"))
            .find(|p| p.is_file())
    });
    found.unwrap_or_else(|| panic!("valgrind is not installed: run `bash scripts/setup.sh`"))
}
