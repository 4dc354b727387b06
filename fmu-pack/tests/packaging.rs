//! The archives as a user unpacks them: entry modes, no empty folders, the same
//! bytes from the same inputs, dates from `SOURCE_DATE_EPOCH`, and GUIDs that
//! differ between models (and not between equal ones).

use fmu_pack::stamp::Stamp;
use std::collections::{BTreeMap, HashMap};
use std::io::Read;
use std::path::{Path, PathBuf};

/// Stands in for libfmu.so: the packer copies the bytes, it does not read them.
const LIBRARY: &[u8] = b"\x7fELF not really a library, but bytes to copy";

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .to_path_buf()
}

fn fresh(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fmu-pack-packaging-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Every entry of the archive at `path`: name → (unix mode, DOS time, bytes).
type Entries = BTreeMap<String, (u32, (u16, u8, u8, u8, u8, u8), Vec<u8>)>;

fn entries_of(bytes: &[u8]) -> Entries {
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
    let mut out = BTreeMap::new();
    for i in 0..z.len() {
        let mut e = z.by_index(i).unwrap();
        let t = e.last_modified().expect("every entry is dated");
        let time = (
            t.year(),
            t.month(),
            t.day(),
            t.hour(),
            t.minute(),
            t.second(),
        );
        let mode = e.unix_mode().expect("every entry has a unix mode");
        let mut data = Vec::new();
        e.read_to_end(&mut data).unwrap();
        out.insert(e.name().to_string(), (mode, time, data));
    }
    out
}

fn entries(path: &Path) -> Entries {
    entries_of(&std::fs::read(path).unwrap())
}

/// Modes are folders 0755 and files 0644; no folder is empty.
fn assert_modes_and_no_empty_folders(path: &Path) {
    let all = entries(path);
    assert!(!all.is_empty(), "{} is empty", path.display());
    for (name, (mode, _, _)) in &all {
        if name.ends_with('/') {
            assert_eq!(
                *mode,
                0o040755,
                "{}: folder {name} mode {mode:o}",
                path.display()
            );
            assert!(
                all.keys()
                    .any(|k| k.len() > name.len() && k.starts_with(name.as_str())),
                "{}: empty folder {name}",
                path.display()
            );
        } else {
            assert_eq!(
                *mode,
                0o100644,
                "{}: file {name} mode {mode:o}",
                path.display()
            );
        }
    }
}

fn pack(tag: &str) -> (PathBuf, Vec<PathBuf>) {
    let out = fresh(tag);
    let files = fmu_pack::pack_all(&out, LIBRARY).unwrap();
    (out, files)
}

#[test]
fn packing_twice_gives_the_same_bytes_with_unix_modes_and_no_empty_folders() {
    let (a, files_a) = pack("a");
    let (b, files_b) = pack("b");
    assert_eq!(files_a.len(), 7, "six FMUs and Robot.ssp: {files_a:?}");
    assert_eq!(files_a.len(), files_b.len());
    for f in &files_a {
        let name = f.file_name().unwrap();
        let (x, y) = (
            std::fs::read(f).unwrap(),
            std::fs::read(b.join(name)).unwrap(),
        );
        assert!(x == y, "{name:?} differs between two packs");
        assert_modes_and_no_empty_folders(f);
    }
    // The FMUs inside the SSP are the same files, and as well formed.
    let ssp = entries(&a.join("Robot.ssp"));
    for (name, (_, _, data)) in ssp.iter().filter(|(n, _)| n.ends_with(".fmu")) {
        let alone = std::fs::read(a.join(name.trim_start_matches("resources/"))).unwrap();
        assert!(*data == alone, "{name} in Robot.ssp is not the packed FMU");
    }
    // Models without resources ship no resources/ folder at all.
    let kin = entries(&a.join("Kinematics.fmu"));
    assert!(
        !kin.keys().any(|k| k.starts_with("resources")),
        "{:?}",
        kin.keys()
    );
    let fc = entries(&a.join("FuzzyController.fmu"));
    assert!(
        fc.contains_key("resources/navigation.fcl"),
        "{:?}",
        fc.keys()
    );
    // Undated (SOURCE_DATE_EPOCH unset in the test run): 1980-01-01, no date in the XML.
    if std::env::var_os(fmu_pack::stamp::SOURCE_DATE_EPOCH).is_none() {
        for (name, (_, time, _)) in &kin {
            assert_eq!(*time, (1980, 1, 1, 0, 0, 0), "{name}");
        }
        let xml = String::from_utf8(kin["modelDescription.xml"].2.clone()).unwrap();
        assert!(!xml.contains("generationDateAndTime"), "{xml}");
    }
}

#[test]
fn a_source_date_epoch_dates_every_entry_and_the_model_description() {
    let out = fresh("dated");
    let info = fmu::registry::builtin("Robot").unwrap();
    let stamp = Stamp::parse("1798256471").unwrap(); // 2026-12-26T03:41:11Z
    let p = out.join("Robot.fmu");
    fmu_pack::archive::write_fmu_dated(&p, &info, "Robot", LIBRARY, Some(stamp)).unwrap();
    let all = entries(&p);
    for (name, (_, time, _)) in &all {
        // DOS times have a 2-second resolution: rounded down.
        assert_eq!(*time, (2026, 12, 26, 3, 41, 10), "{name}");
    }
    let xml = String::from_utf8(all["modelDescription.xml"].2.clone()).unwrap();
    assert!(
        xml.contains("generationDateAndTime=\"2026-12-26T03:41:11Z\""),
        "{xml}"
    );
    assert_modes_and_no_empty_folders(&p);
    // The same date twice: the same bytes; another date: other bytes.
    let q = out.join("Robot2.fmu");
    fmu_pack::archive::write_fmu_dated(&q, &info, "Robot", LIBRARY, Some(stamp)).unwrap();
    assert!(std::fs::read(&p).unwrap() == std::fs::read(&q).unwrap());
    let later = Stamp::parse("1798256500").unwrap();
    fmu_pack::archive::write_fmu_dated(&q, &info, "Robot", LIBRARY, Some(later)).unwrap();
    assert!(std::fs::read(&p).unwrap() != std::fs::read(&q).unwrap());
}

fn guid_of(fmu: &Path) -> String {
    let xml = String::from_utf8(entries(fmu)["modelDescription.xml"].2.clone()).unwrap();
    let at = xml.find(" guid=\"").expect("a guid attribute") + 7;
    xml[at..at + xml[at..].find('"').unwrap()].to_string()
}

fn export(rules: &str, out: &Path, name: &str) -> PathBuf {
    let src = workspace().join("rules").join(rules);
    let text = std::fs::read_to_string(&src).unwrap();
    let p = out.join(format!("{name}.fmu"));
    fmu_pack::export_fcl(&text, &src, &p, Some(name), LIBRARY).unwrap();
    p
}

#[test]
fn all_guids_differ_across_the_six_fmus_and_three_exports() {
    let (dir, files) = pack("guids");
    let mut fmus: Vec<PathBuf> = files
        .into_iter()
        .filter(|f| f.extension().unwrap() == "fmu")
        .collect();
    assert_eq!(fmus.len(), 6);
    let ex = fresh("guids-export");
    fmus.push(export("navigation.fcl", &ex, "Navigation"));
    fmus.push(export("navigation.fcl", &ex, "Steering"));
    fmus.push(export("formation.fcl", &ex, "FormationRules"));
    let mut seen: HashMap<String, PathBuf> = HashMap::new();
    for f in &fmus {
        let g = guid_of(f);
        assert!(
            g.starts_with('{') && g.ends_with('}') && g.len() == 38,
            "{g}"
        );
        if let Some(other) = seen.insert(g.clone(), f.clone()) {
            panic!("{} and {} share GUID {g}", f.display(), other.display());
        }
    }
    assert_eq!(seen.len(), 9);
    // Equal inputs, equal GUIDs: the same export again, and the bundled
    // controller exported under its own name is the packed FuzzyController.
    let again = fresh("guids-again");
    assert_eq!(
        guid_of(&export("navigation.fcl", &again, "Navigation")),
        guid_of(&ex.join("Navigation.fmu"))
    );
    assert_eq!(
        guid_of(&export("navigation.fcl", &again, "FuzzyController")),
        guid_of(&dir.join("FuzzyController.fmu"))
    );
}

#[test]
fn the_runtime_recognises_a_renamed_controller_by_its_guid() {
    let ex = fresh("resolve");
    let fmu = export("navigation.fcl", &ex, "Navigation");
    let res = ex.join("resources");
    std::fs::create_dir_all(&res).unwrap();
    for (name, (_, _, data)) in entries(&fmu) {
        if let Some(file) = name.strip_prefix("resources/").filter(|f| !f.is_empty()) {
            std::fs::write(res.join(file), data).unwrap();
        }
    }
    let guid = guid_of(&fmu);
    let found = fmu::registry::resolve(&guid, Some(&res)).unwrap();
    assert_eq!(found.info.model_name, "Navigation");
    assert_eq!(found.info.guid(), guid);
    // Renamed behind the packer's back, the FMU no longer matches its GUID.
    std::fs::write(
        res.join(fmu::models::fuzzy_controller::MODEL_NAME_FILE),
        "Other",
    )
    .unwrap();
    assert!(fmu::registry::resolve(&guid, Some(&res)).is_err());
}
