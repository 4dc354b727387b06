//! Conformance with fuzzylite 6 on the 18 examples of the Debian package `fuzzylite`.
//!
//! The references are built by the `fuzzylite` CLI itself, never by this crate:
//! 1. `fuzzylite -i X.fcl -if fcl -of fll` imports the example as fuzzylite reads it;
//! 2. every `Centroid`, `Bisector`, `SmallestOfMaximum`, `LargestOfMaximum` and
//!    `MeanOfMaximum` resolution in that FLL is raised to 100000 (the "high-resolution
//!    reference", within about 5e-6 of exact);
//! 3. `fuzzylite -of fld -d inputs.fld` evaluates the shipped input rows and 1,000
//!    seeded random rows inside each input's RANGE, in order, with one engine.
//!
//! The engine must then match:
//! - the high-resolution reference within 1e-4 of each output's range for COG,
//!   COGS and weighted methods and within 1e-3 for COA, LM, RM and MM;
//! - fuzzylite at its FCL default resolution 100, on the same inputs, to 1e-9
//!   (our `resolution: Some(100)` mode is fuzzylite's midpoint rule);
//! - the shipped `.fld` files, evaluated at the resolution of the shipped `.fll`
//!   that produced them (200 or 500 for several examples; FCL cannot state it),
//!   to 1e-9 beyond what fuzzylite itself achieves: those files print 9 decimals
//!   and their inputs are rounded to 9 decimals, so fuzzylite re-run on the
//!   printed inputs reproduces them only to 4e-8 on `cubic_approximator` (slope
//!   75). The allowed error of each value is 1e-9 + |fuzzylite re-run − shipped|.
//!
//! Generated references are cached under the cargo target dir
//! (`CARGO_TARGET_TMPDIR/fuzzylite-reference/`), keyed by a stamp of everything
//! that goes into them; a rerun with an unchanged stamp does not call fuzzylite.
//! Run with `--nocapture` to see the per-example maximum errors.

use fuzzy_dsl::{Engine, EngineOptions};
use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

/// Where the Debian package puts the examples.
const EXAMPLES_DIR: &str = "/usr/share/doc/fuzzylite/examples";
/// Number of `.fcl` examples the package ships.
const EXAMPLE_COUNT: usize = 18;
/// Resolution of the integral defuzzifiers in the high-resolution reference.
const HIGH_RESOLUTION: u32 = 100_000;
/// Random rows per example.
const RANDOM_ROWS: usize = 1000;
/// Seed of the random rows.
const SEED: u64 = 0x00C0_FFEE_F022_2024;
/// Bumped whenever the way references are generated changes.
const GENERATOR_VERSION: &str = "conformance-reference v2";
/// Decimals fuzzylite writes into the reference `.fld` files.
const DECIMALS: &str = "15";
/// Worker threads for reference generation (the CI machine has 2 cores).
const WORKERS: usize = 2;

const SETUP_HINT: &str = "run `bash scripts/setup.sh` to install the Debian package `fuzzylite`";

// ---------------------------------------------------------------- tables

/// A parsed `.fld` table: a header of names, then rows of numbers.
#[derive(Debug, Clone)]
struct Table {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Table {
    fn parse(text: &str, origin: &str) -> Table {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
        let (_, header) = lines
            .next()
            .unwrap_or_else(|| panic!("{origin}: empty table"));
        let names: Vec<String> = header.split_whitespace().map(str::to_owned).collect();
        let rows = lines
            .map(|(i, l)| {
                let row: Vec<f64> = l
                    .split_whitespace()
                    .map(|f| {
                        parse_number(f)
                            .unwrap_or_else(|| panic!("{origin}:{}: bad number `{f}`", i + 1))
                    })
                    .collect();
                assert_eq!(
                    row.len(),
                    names.len(),
                    "{origin}:{}: {} fields, header has {}",
                    i + 1,
                    row.len(),
                    names.len()
                );
                row
            })
            .collect();
        Table { names, rows }
    }

    fn read(path: &Path) -> Table {
        let text = std::fs::read_to_string(path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        Table::parse(&text, &path.display().to_string())
    }

    /// The first `n` columns.
    fn first_columns(&self, n: usize) -> Table {
        Table {
            names: self.names[..n].to_vec(),
            rows: self.rows.iter().map(|r| r[..n].to_vec()).collect(),
        }
    }

    fn column(&self, name: &str) -> usize {
        self.names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column `{name}` in {:?}", self.names))
    }

    /// Writes the table so that every value reads back as the same `f64`.
    fn to_fld(&self) -> String {
        let mut s = self.names.join(" ");
        s.push('\n');
        for row in &self.rows {
            let fields: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
            s.push_str(&fields.join(" "));
            s.push('\n');
        }
        s
    }
}

/// Parses a number as fuzzylite writes it (`nan`, `-nan`, `inf`, `-inf` included).
fn parse_number(field: &str) -> Option<f64> {
    let lower = field.to_ascii_lowercase();
    match lower.trim_start_matches(['+', '-']) {
        "nan" => Some(f64::NAN),
        "inf" | "infinity" => Some(if lower.starts_with('-') {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        }),
        _ => field.parse().ok(),
    }
}

// ---------------------------------------------------------------- FLL facts

/// What the tests need to know about an output variable, read from fuzzylite's FLL.
#[derive(Debug, Clone)]
struct OutputFacts {
    name: String,
    range: (f64, f64),
    /// fuzzylite's defuzzifier class name, e.g. `Centroid`, `WeightedAverage`.
    defuzzifier: String,
    /// Its resolution, for the integral defuzzifiers.
    resolution: Option<u32>,
}

/// Input names and ranges and output facts of an FLL file, in declaration order.
#[derive(Debug, Clone)]
struct FllFacts {
    inputs: Vec<(String, (f64, f64))>,
    outputs: Vec<OutputFacts>,
}

const INTEGRAL_DEFUZZIFIERS: [&str; 5] = [
    "Centroid",
    "Bisector",
    "SmallestOfMaximum",
    "LargestOfMaximum",
    "MeanOfMaximum",
];

fn parse_fll(text: &str, origin: &str) -> FllFacts {
    enum Section {
        Input,
        Output,
        Other,
    }
    let mut facts = FllFacts {
        inputs: Vec::new(),
        outputs: Vec::new(),
    };
    let mut section = Section::Other;
    for line in text.lines() {
        let line = line.trim();
        let (key, value) = match line.split_once(':') {
            Some((k, v)) => (k.trim(), v.trim()),
            None => continue,
        };
        match key {
            "InputVariable" => {
                section = Section::Input;
                facts
                    .inputs
                    .push((value.to_owned(), (f64::NEG_INFINITY, f64::INFINITY)));
            }
            "OutputVariable" => {
                section = Section::Output;
                facts.outputs.push(OutputFacts {
                    name: value.to_owned(),
                    range: (f64::NEG_INFINITY, f64::INFINITY),
                    defuzzifier: String::new(),
                    resolution: None,
                });
            }
            "RuleBlock" | "Engine" => section = Section::Other,
            "range" => {
                let v: Vec<f64> = value
                    .split_whitespace()
                    .map(|f| parse_number(f).unwrap_or_else(|| panic!("{origin}: range `{line}`")))
                    .collect();
                assert_eq!(v.len(), 2, "{origin}: range `{line}`");
                match section {
                    Section::Input => facts.inputs.last_mut().unwrap().1 = (v[0], v[1]),
                    Section::Output => facts.outputs.last_mut().unwrap().range = (v[0], v[1]),
                    Section::Other => {}
                }
            }
            "defuzzifier" => {
                if let Section::Output = section {
                    let out = facts.outputs.last_mut().unwrap();
                    let mut parts = value.split_whitespace();
                    out.defuzzifier = parts.next().unwrap_or("").to_owned();
                    if INTEGRAL_DEFUZZIFIERS.contains(&out.defuzzifier.as_str()) {
                        out.resolution = parts.next().and_then(|r| r.parse().ok());
                    }
                }
            }
            _ => {}
        }
    }
    facts
}

/// Rewrites every integral defuzzifier line of an FLL to `resolution`.
fn with_resolution(fll: &str, resolution: u32, origin: &str) -> String {
    let mut out = String::with_capacity(fll.len());
    for line in fll.lines() {
        let trimmed = line.trim_start();
        let indent = &line[..line.len() - trimmed.len()];
        let replaced = trimmed.strip_prefix("defuzzifier:").and_then(|rest| {
            let mut parts = rest.split_whitespace();
            let class = parts.next()?;
            if !INTEGRAL_DEFUZZIFIERS.contains(&class) {
                return None;
            }
            let old: u32 = parts
                .next()
                .and_then(|r| r.parse().ok())
                .unwrap_or_else(|| {
                    panic!("{origin}: integral defuzzifier without resolution: `{line}`")
                });
            assert!(old > 0, "{origin}: `{line}`");
            Some(format!("{indent}defuzzifier: {class} {resolution}"))
        });
        out.push_str(replaced.as_deref().unwrap_or(line));
        out.push('\n');
    }
    out
}

// ---------------------------------------------------------------- fuzzylite

/// Runs the fuzzylite CLI; panics with its output when it fails or writes nothing.
///
/// fuzzylite exits 0 even when an import fails, so success is judged by `expect`
/// existing and being non-empty afterwards.
fn fuzzylite(args: &[&str], expect: &Path) {
    let _ = std::fs::remove_file(expect);
    let out = Command::new("fuzzylite")
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run `fuzzylite` ({e}); {SETUP_HINT}"));
    let written = std::fs::metadata(expect)
        .map(|m| m.len() > 0)
        .unwrap_or(false);
    assert!(
        out.status.success() && written,
        "`fuzzylite {}` failed (status {}, output file {}):\n{}{}",
        args.join(" "),
        out.status,
        if written { "written" } else { "missing" },
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The version banner fuzzylite prints without arguments (part of the cache stamp).
fn fuzzylite_version() -> String {
    let out = Command::new("fuzzylite")
        .output()
        .unwrap_or_else(|e| panic!("cannot run `fuzzylite` ({e}); {SETUP_HINT}"));
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    let version = text
        .lines()
        .find(|l| l.trim_start().starts_with("version"))
        .unwrap_or_else(|| panic!("`fuzzylite` printed no version banner:\n{text}\n{SETUP_HINT}"));
    version.trim().to_owned()
}

// ---------------------------------------------------------------- examples

/// One Debian example: its FCL and the shipped FLL and FLD beside it.
#[derive(Debug, Clone)]
struct Example {
    /// Path below the examples dir without extension, e.g. `mamdani/SimpleDimmer`.
    key: String,
    fcl: PathBuf,
    shipped_fll: PathBuf,
    shipped_fld: PathBuf,
}

fn find_fcl(dir: &Path, found: &mut Vec<PathBuf>) {
    let entries = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot list {} ({e}); {SETUP_HINT}", dir.display()));
    for entry in entries {
        let path = entry.expect("directory entry").path();
        if path.is_dir() {
            find_fcl(&path, found);
        } else if path.extension().is_some_and(|e| e == "fcl") {
            found.push(path);
        }
    }
}

fn examples() -> Vec<Example> {
    let root = Path::new(EXAMPLES_DIR);
    let mut fcl = Vec::new();
    find_fcl(root, &mut fcl);
    fcl.sort();
    assert_eq!(
        fcl.len(),
        EXAMPLE_COUNT,
        "expected {EXAMPLE_COUNT} .fcl examples under {EXAMPLES_DIR}, found {}; {SETUP_HINT}",
        fcl.len()
    );
    fcl.into_iter()
        .map(|fcl| {
            let key = fcl
                .strip_prefix(root)
                .unwrap()
                .with_extension("")
                .to_string_lossy()
                .into_owned();
            let ex = Example {
                key,
                shipped_fll: fcl.with_extension("fll"),
                shipped_fld: fcl.with_extension("fld"),
                fcl,
            };
            for p in [&ex.shipped_fll, &ex.shipped_fld] {
                assert!(p.is_file(), "missing {}; {SETUP_HINT}", p.display());
            }
            ex
        })
        .collect()
}

// ---------------------------------------------------------------- references

/// Everything fuzzylite produced for one example.
#[derive(Debug, Clone)]
struct Reference {
    example: Example,
    /// The example as fuzzylite imported it from FCL.
    facts: FllFacts,
    /// Facts of the shipped `.fll` (its resolutions produced the shipped `.fld`).
    shipped_facts: FllFacts,
    /// Input columns of the shipped `.fld`.
    shipped_inputs: Table,
    /// The shipped `.fld`, inputs and outputs.
    shipped: Table,
    /// Seeded random rows within each input's RANGE.
    random_inputs: Table,
    /// fuzzylite at resolution 100000 on the shipped rows.
    high_shipped: Table,
    /// fuzzylite at resolution 100000 on the random rows.
    high_random: Table,
    /// fuzzylite at its FCL default resolution (100) on the shipped rows.
    default_shipped: Table,
    /// fuzzylite with the shipped `.fll` (its resolutions) on the shipped rows.
    shipped_rerun: Table,
}

/// A 64-bit FNV-1a hash, stable across Rust versions (for the cache stamp).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// splitmix64: a small, well-mixed, seedable generator.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random_inputs(facts: &FllFacts, key: &str) -> Table {
    let mut rng = SplitMix64(SEED ^ fnv1a(key.as_bytes()));
    let rows = (0..RANDOM_ROWS)
        .map(|_| {
            facts
                .inputs
                .iter()
                .map(|(name, (lo, hi))| {
                    assert!(
                        lo.is_finite() && hi.is_finite(),
                        "{key}: input `{name}` has no finite range"
                    );
                    lo + (hi - lo) * rng.next_f64()
                })
                .collect()
        })
        .collect();
    Table {
        names: facts.inputs.iter().map(|(n, _)| n.clone()).collect(),
        rows,
    }
}

fn cache_root() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzzylite-reference")
}

/// Builds (or reads from the cache) the references of one example.
fn build_reference(example: &Example, version: &str) -> Reference {
    let dir = cache_root().join(example.key.replace('/', "__"));
    std::fs::create_dir_all(&dir).expect("create cache dir");
    let fcl_src = std::fs::read(&example.fcl).expect("read fcl");
    let shipped_src = std::fs::read(&example.shipped_fld).expect("read shipped fld");
    let stamp = format!(
        "{GENERATOR_VERSION}\n{version}\nresolution {HIGH_RESOLUTION}\nrows {RANDOM_ROWS}\n\
         seed {SEED}\ndecimals {DECIMALS}\nfcl {:016x}\nfld {:016x}\n",
        fnv1a(&fcl_src),
        fnv1a(&shipped_src)
    );
    let stamp_path = dir.join("stamp");
    let p = |name: &str| dir.join(name);
    let shipped = Table::read(&example.shipped_fld);
    let shipped_facts = parse_fll(
        &std::fs::read_to_string(&example.shipped_fll).expect("read shipped fll"),
        &example.key,
    );

    let fresh = std::fs::read_to_string(&stamp_path).is_ok_and(|s| s == stamp);
    if !fresh {
        let _ = std::fs::remove_file(&stamp_path);
        let fcl = example.fcl.to_str().expect("utf-8 path");
        let s = |path: &Path| path.to_str().expect("utf-8 path").to_owned();
        fuzzylite(
            &[
                "-i",
                fcl,
                "-if",
                "fcl",
                "-o",
                &s(&p("import.fll")),
                "-of",
                "fll",
                "-decimals",
                DECIMALS,
            ],
            &p("import.fll"),
        );
        let imported = std::fs::read_to_string(p("import.fll")).expect("read import.fll");
        let facts = parse_fll(&imported, &example.key);
        std::fs::write(
            p("high.fll"),
            with_resolution(&imported, HIGH_RESOLUTION, &example.key),
        )
        .expect("write high.fll");
        let inputs = shipped.first_columns(facts.inputs.len());
        std::fs::write(p("shipped_inputs.fld"), inputs.to_fld()).expect("write inputs");
        std::fs::write(
            p("random_inputs.fld"),
            random_inputs(&facts, &example.key).to_fld(),
        )
        .expect("write inputs");
        let shipped_fll = s(&example.shipped_fll);
        for (engine, data, out) in [
            (
                shipped_fll.as_str(),
                "shipped_inputs.fld",
                "shipped_rerun.fld",
            ),
            ("import.fll", "shipped_inputs.fld", "default_shipped.fld"),
            ("high.fll", "shipped_inputs.fld", "high_shipped.fld"),
            ("high.fll", "random_inputs.fld", "high_random.fld"),
        ] {
            fuzzylite(
                &[
                    "-i",
                    &s(&dir.join(engine)),
                    "-if",
                    "fll",
                    "-o",
                    &s(&p(out)),
                    "-of",
                    "fld",
                    "-d",
                    &s(&p(data)),
                    "-decimals",
                    DECIMALS,
                ],
                &p(out),
            );
        }
        std::fs::write(&stamp_path, &stamp).expect("write stamp");
    }

    let facts = parse_fll(
        &std::fs::read_to_string(p("import.fll")).expect("read import.fll"),
        &example.key,
    );
    let reference = Reference {
        example: example.clone(),
        shipped_inputs: Table::read(&p("shipped_inputs.fld")),
        random_inputs: Table::read(&p("random_inputs.fld")),
        high_shipped: Table::read(&p("high_shipped.fld")),
        high_random: Table::read(&p("high_random.fld")),
        default_shipped: Table::read(&p("default_shipped.fld")),
        shipped_rerun: Table::read(&p("shipped_rerun.fld")),
        facts,
        shipped_facts,
        shipped,
    };
    check_reference_shape(&reference);
    reference
}

/// The reference files have the rows and columns they must have.
fn check_reference_shape(r: &Reference) {
    let key = &r.example.key;
    let width = r.facts.inputs.len() + r.facts.outputs.len();
    assert!(
        !r.facts.outputs.is_empty(),
        "{key}: fuzzylite imported no outputs"
    );
    for (name, t, rows) in [
        ("high_shipped", &r.high_shipped, r.shipped.rows.len()),
        ("default_shipped", &r.default_shipped, r.shipped.rows.len()),
        ("shipped_rerun", &r.shipped_rerun, r.shipped.rows.len()),
        ("high_random", &r.high_random, RANDOM_ROWS),
    ] {
        assert_eq!(t.names.len(), width, "{key}/{name}: columns {:?}", t.names);
        assert_eq!(t.rows.len(), rows, "{key}/{name}: row count");
    }
    assert_eq!(
        r.shipped.names, r.high_shipped.names,
        "{key}: shipped header"
    );
}

/// All references, generated once per test process (in parallel, [`WORKERS`] threads).
fn references() -> &'static [Reference] {
    static REFS: OnceLock<Vec<Reference>> = OnceLock::new();
    REFS.get_or_init(|| {
        let version = fuzzylite_version();
        let examples = examples();
        let next = AtomicUsize::new(0);
        let slots: Mutex<Vec<Option<Reference>>> = Mutex::new(vec![None; examples.len()]);
        std::thread::scope(|scope| {
            for _ in 0..WORKERS {
                scope.spawn(|| loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= examples.len() {
                        break;
                    }
                    let r = build_reference(&examples[i], &version);
                    slots.lock().unwrap()[i] = Some(r);
                });
            }
        });
        slots
            .into_inner()
            .unwrap()
            .into_iter()
            .map(|r| r.expect("every reference built"))
            .collect()
    })
}

// ---------------------------------------------------------------- our engine

/// Evaluates `inputs` in order with one engine compiled at `resolution`;
/// returns a table with the output columns in the engine's order.
fn evaluate(r: &Reference, resolution: Option<usize>, inputs: &Table) -> Table {
    let key = &r.example.key;
    let src = std::fs::read_to_string(&r.example.fcl).expect("read fcl");
    let (file, _warnings) = fuzzy_dsl::load(&src).unwrap_or_else(|diags| {
        panic!(
            "{key}: our parser rejects the example:\n{}",
            fuzzy_dsl::diag::render_all(&diags, &src, key)
        )
    });
    let options = EngineOptions {
        resolution,
        ..EngineOptions::default()
    };
    let mut engine = Engine::compile(&file.blocks[0], &options)
        .unwrap_or_else(|e| panic!("{key}: the engine does not compile the example: {e}"));
    let columns: Vec<usize> = inputs
        .names
        .iter()
        .map(|n| {
            engine
                .input_index(n)
                .unwrap_or_else(|| panic!("{key}: engine has no input `{n}`"))
        })
        .collect();
    let mut x = vec![0.0; engine.input_names().len()];
    let mut y = vec![0.0; engine.output_names().len()];
    let rows = inputs
        .rows
        .iter()
        .map(|row| {
            for (&c, &v) in columns.iter().zip(row) {
                x[c] = v;
            }
            engine.evaluate(&x, &mut y);
            y.clone()
        })
        .collect();
    Table {
        names: engine.output_names().to_vec(),
        rows,
    }
}

/// Largest |ours − theirs| per output; `Err` lists the first mismatches.
struct Comparison {
    /// (output name, max abs error, tolerance used for the worst row).
    per_output: Vec<(String, f64, f64)>,
    failures: Vec<String>,
}

/// Compares `ours` (outputs only) with the output columns of `theirs` (inputs then
/// outputs) row by row; `tolerance(output, row, expected)` gives the allowed error.
fn compare(
    ours: &Table,
    theirs: &Table,
    inputs: &Table,
    tolerance: impl Fn(&str, usize, f64) -> f64,
) -> Comparison {
    assert_eq!(ours.rows.len(), theirs.rows.len(), "row count");
    let mut per_output = Vec::new();
    let mut failures = Vec::new();
    for (o, name) in ours.names.iter().enumerate() {
        let t = theirs.column(name);
        let mut worst = (0.0f64, tolerance(name, 0, theirs.rows[0][t]));
        for (row, (a, b)) in ours.rows.iter().zip(&theirs.rows).enumerate() {
            let (mine, want) = (a[o], b[t]);
            let tol = tolerance(name, row, want);
            let err = if mine.is_nan() && want.is_nan() {
                0.0
            } else if mine.is_nan() || want.is_nan() {
                f64::INFINITY
            } else if mine == want {
                0.0
            } else {
                (mine - want).abs()
            };
            if err > worst.0 {
                worst = (err, tol);
            }
            // A NaN tolerance fails too.
            let within = err <= tol;
            if !within && failures.len() < 5 {
                failures.push(format!(
                    "{name} row {row} inputs {:?}: ours {mine} fuzzylite {want} (|err| {err:.3e} > {tol:.1e})",
                    inputs.rows[row]
                ));
            }
        }
        per_output.push((name.clone(), worst.0, worst.1));
    }
    Comparison {
        per_output,
        failures,
    }
}

/// Runs `check` on every example, prints one line per example, fails with all
/// mismatches at the end (so one run shows every broken example).
fn check_all(title: &str, check: impl Fn(&Reference) -> Vec<Comparison>) {
    let mut report = format!("{title}\n");
    let mut failed = BTreeSet::new();
    let mut details = String::new();
    for r in references() {
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| check(r)));
        let key = &r.example.key;
        match result {
            Ok(comparisons) => {
                let mut line = format!("  {key:<42}");
                for c in &comparisons {
                    for (name, err, tol) in &c.per_output {
                        let _ = write!(line, " {name}={err:.2e}(tol {tol:.0e})");
                    }
                    for f in &c.failures {
                        failed.insert(key.clone());
                        let _ = writeln!(details, "{key}: {f}");
                    }
                }
                let _ = writeln!(report, "{line}");
            }
            Err(panic) => {
                failed.insert(key.clone());
                let msg = panic
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| panic.downcast_ref::<&str>().map(ToString::to_string))
                    .unwrap_or_default();
                let _ = writeln!(report, "  {key:<42} PANIC");
                let _ = writeln!(details, "{key}: {msg}");
            }
        }
    }
    println!("{report}");
    assert!(
        failed.is_empty(),
        "{title}: {} of {} examples fail: {failed:?}\n{details}",
        failed.len(),
        references().len()
    );
}

/// Allowed error against the high-resolution reference, as a fraction of range.
fn high_resolution_tolerance(output: &OutputFacts) -> f64 {
    let fraction = match output.defuzzifier.as_str() {
        "Centroid" | "WeightedAverage" | "WeightedSum" => 1e-4,
        "Bisector" | "SmallestOfMaximum" | "LargestOfMaximum" | "MeanOfMaximum" => 1e-3,
        other => panic!("unexpected fuzzylite defuzzifier `{other}`"),
    };
    let (lo, hi) = output.range;
    assert!(
        lo.is_finite() && hi.is_finite() && hi > lo,
        "output `{}` has no finite range",
        output.name
    );
    fraction * (hi - lo)
}

fn output_facts<'a>(facts: &'a FllFacts, name: &str) -> &'a OutputFacts {
    facts
        .outputs
        .iter()
        .find(|o| o.name == name)
        .unwrap_or_else(|| panic!("fuzzylite has no output `{name}`"))
}

// ---------------------------------------------------------------- tests

#[test]
fn references_are_built_by_fuzzylite() {
    let refs = references();
    assert_eq!(refs.len(), EXAMPLE_COUNT);
    // The high-resolution reference must really differ from resolution 100 where
    // an integral defuzzifier is involved, and only by what sampling explains.
    let mut moved = 0;
    for r in refs {
        for o in &r.facts.outputs {
            let a = r.high_shipped.column(&o.name);
            let b = r.default_shipped.column(&o.name);
            let max = r
                .high_shipped
                .rows
                .iter()
                .zip(&r.default_shipped.rows)
                .map(|(x, y)| (x[a] - y[b]).abs())
                .filter(|d| d.is_finite())
                .fold(0.0, f64::max);
            let span = o.range.1 - o.range.0;
            if o.resolution.is_some() {
                assert!(
                    max < 0.05 * span,
                    "{} {}: resolution 100 vs 100000 differ by {max}",
                    r.example.key,
                    o.name
                );
                if max > 1e-6 * span {
                    moved += 1;
                }
            } else {
                assert!(
                    max <= 1e-12 * span.max(1.0),
                    "{} {}: a non-integral defuzzifier changed with resolution ({max})",
                    r.example.key,
                    o.name
                );
            }
        }
    }
    assert!(
        moved >= 8,
        "only {moved} outputs changed with the resolution"
    );
}

#[test]
fn matches_high_resolution_fuzzylite_on_shipped_and_random_rows() {
    check_all(
        "max |ours exact − fuzzylite at resolution 100000| (shipped rows, random rows)",
        |r| {
            let tol = |name: &str, _, _| high_resolution_tolerance(output_facts(&r.facts, name));
            let shipped = evaluate(r, None, &r.shipped_inputs);
            let random = evaluate(r, None, &r.random_inputs);
            vec![
                compare(&shipped, &r.high_shipped, &r.shipped_inputs, tol),
                compare(&random, &r.high_random, &r.random_inputs, tol),
            ]
        },
    );
}

#[test]
fn resolution_100_matches_fuzzylite_default_to_1e9() {
    check_all(
        "max |ours at resolution 100 − fuzzylite from FCL (resolution 100)| on the shipped rows",
        |r| {
            let ours = evaluate(r, Some(100), &r.shipped_inputs);
            vec![compare(
                &ours,
                &r.default_shipped,
                &r.shipped_inputs,
                |_, _, _| 1e-9,
            )]
        },
    );
}

#[test]
fn matches_shipped_fld_at_the_shipped_resolution() {
    check_all(
        "max |ours at the shipped .fll resolution − shipped .fld|",
        |r| {
            // Outputs may use different resolutions (200 and 500 in SimpleDimmerChained):
            // evaluate once per resolution and compare the outputs that use it.
            let resolutions: BTreeSet<u32> = r
                .shipped_facts
                .outputs
                .iter()
                .map(|o| o.resolution.unwrap_or(100))
                .collect();
            resolutions
                .into_iter()
                .map(|res| {
                    let all = evaluate(r, Some(res as usize), &r.shipped_inputs);
                    let keep: Vec<usize> = all
                        .names
                        .iter()
                        .enumerate()
                        .filter(|(_, n)| {
                            output_facts(&r.shipped_facts, n).resolution.unwrap_or(100) == res
                        })
                        .map(|(i, _)| i)
                        .collect();
                    let ours = Table {
                        names: keep.iter().map(|&i| all.names[i].clone()).collect(),
                        rows: all
                            .rows
                            .iter()
                            .map(|row| keep.iter().map(|&i| row[i]).collect())
                            .collect(),
                    };
                    compare(&ours, &r.shipped, &r.shipped_inputs, |name, row, want| {
                        let rerun = r.shipped_rerun.rows[row][r.shipped_rerun.column(name)];
                        // NaN (both or one) gives no slack: `compare` judges NaNs.
                        let floor = (rerun - want).abs();
                        let floor = if floor.is_nan() { 0.0 } else { floor };
                        1e-9 + floor
                    })
                })
                .collect()
        },
    );
}
