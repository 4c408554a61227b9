// Rust types come from the C header, so the header stays the one definition of the wire.
use std::path::PathBuf;

fn main() {
    let header = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("include/slm_couple.h");
    println!("cargo:rerun-if-changed={}", header.display());
    let bindings = bindgen::Builder::default()
        .header(header.to_string_lossy())
        .allowlist_type("slm_.*")
        .allowlist_var("SLM_.*")
        .derive_default(true)
        .derive_debug(true)
        .layout_tests(true)
        .generate()
        .expect("bindgen could not read ffi/include/slm_couple.h");
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap()).join("slm_couple.rs");
    bindings.write_to_file(out).expect("write bindings");
}
