//! The checked-in C header `include/fuzzy_dsl.h` is what cbindgen generates from
//! `src/lib.rs` with `cbindgen.toml`. Run with `BLESS=1` to rewrite it.

use std::path::Path;

#[test]
fn header_is_up_to_date() {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config =
        cbindgen::Config::from_file(crate_dir.join("cbindgen.toml")).expect("read cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(crate_dir.join("src/lib.rs"))
        .generate()
        .expect("cbindgen generates the header");
    let mut generated = Vec::new();
    bindings.write(&mut generated);
    let generated = String::from_utf8(generated).expect("utf-8 header");
    let header = crate_dir.join("include/fuzzy_dsl.h");
    if std::env::var_os("BLESS").is_some() {
        std::fs::create_dir_all(header.parent().unwrap()).expect("create include/");
        std::fs::write(&header, &generated).expect("write header");
        return;
    }
    let checked_in = std::fs::read_to_string(&header).unwrap_or_default();
    assert!(
        checked_in == generated,
        "{} is stale: it differs from what cbindgen generates from src/lib.rs.\n\
         Regenerate it with `BLESS=1 cargo test -p fuzzy-capi --test capi_header`.",
        header.display()
    );
    // The generated header really declares the whole API.
    for name in [
        "fz_engine_from_file",
        "fz_engine_from_str",
        "fz_string_free",
        "fz_input_index",
        "fz_output_index",
        "fz_set_input",
        "fz_evaluate",
        "fz_get_output",
        "fz_last_error",
        "fz_engine_free",
        "typedef struct FzEngine FzEngine",
        "#define FZ_ERR_NULL -1",
    ] {
        assert!(generated.contains(name), "header lacks `{name}`");
    }
}
