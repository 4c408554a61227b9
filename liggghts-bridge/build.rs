// Builds the C++ shim over libliggghts and makes its Rust declarations with bindgen.
// MPI flags come from `mpicxx --showme` (Open MPI), LIGGGHTS from /usr/include/liggghts.
use std::path::PathBuf;
use std::process::Command;

fn showme(what: &str) -> Vec<String> {
    let out = Command::new("mpicxx").arg(format!("--showme:{what}")).output().expect("mpicxx not found: install libopenmpi-dev");
    assert!(out.status.success(), "mpicxx --showme:{what} failed");
    String::from_utf8_lossy(&out.stdout).split_whitespace().map(str::to_string).collect()
}

fn main() {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let shim = manifest.join("shim");
    let liggghts_inc = std::env::var("LIGGGHTS_INCLUDE_DIR").unwrap_or_else(|_| "/usr/include/liggghts".into());
    let ffi_inc = slm_ffi_include();
    println!("cargo:rerun-if-changed={}", shim.join("liggghts_shim.cpp").display());
    println!("cargo:rerun-if-changed={}", shim.join("liggghts_shim.h").display());
    println!("cargo:rerun-if-env-changed=LIGGGHTS_INCLUDE_DIR");
    println!("cargo:rerun-if-env-changed=LIGGGHTS_LIB_DIR");

    let compile = showme("compile");
    let mut build = cc::Build::new();
    build
        .cpp(true)
        .file(shim.join("liggghts_shim.cpp"))
        .include(&shim)
        .include(&ffi_inc)
        .include(&liggghts_inc)
        // fix_wall_gran.h needs LIGGGHTS's generated style headers, not in the package
        .include(shim.join("style-stubs"))
        .flag("-std=c++11")
        .flag_if_supported("-Wno-unused-parameter");
    for f in &compile {
        if let Some(dir) = f.strip_prefix("-I") {
            build.include(dir);
        } else {
            build.flag(f);
        }
    }
    build.compile("liggghts_shim");

    if let Ok(dir) = std::env::var("LIGGGHTS_LIB_DIR") {
        println!("cargo:rustc-link-search=native={dir}");
    }
    println!("cargo:rustc-link-lib=dylib=liggghts");
    for f in showme("link") {
        if let Some(dir) = f.strip_prefix("-L") {
            println!("cargo:rustc-link-search=native={dir}");
        } else if let Some(lib) = f.strip_prefix("-l") {
            println!("cargo:rustc-link-lib=dylib={lib}");
        } else if f.starts_with("-Wl,") {
            println!("cargo:rustc-link-arg={f}");
        }
    }
    // libliggghts must bind to the shim's MPI_Finalize / MPI_Abort (they turn LIGGGHTS's
    // Error::all / Error::one into an error the bridge can report), so export them.
    println!("cargo:rustc-link-arg-bins=-Wl,--export-dynamic-symbol=MPI_Finalize");
    println!("cargo:rustc-link-arg-bins=-Wl,--export-dynamic-symbol=MPI_Abort");

    let mut bg = bindgen::Builder::default()
        .header(shim.join("liggghts_shim.h").to_string_lossy())
        .clang_arg(format!("-I{}", ffi_inc.display()))
        .allowlist_function("slm_lig_.*")
        .allowlist_var("SLM_LIG_.*")
        .allowlist_type("slm_lig")
        .blocklist_type("slm_particle")
        .blocklist_type("slm_particle_force")
        .raw_line("use slm_ffi::wire::{slm_particle, slm_particle_force};")
        .opaque_type("slm_lig");
    for f in &compile {
        if f.starts_with("-I") {
            bg = bg.clang_arg(f);
        }
    }
    let bindings = bg.generate().expect("bindgen could not read shim/liggghts_shim.h");
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap()).join("liggghts_shim.rs");
    bindings.write_to_file(out).expect("write shim bindings");
}

// The ffi crate's include directory (a sibling crate in the workspace).
fn slm_ffi_include() -> PathBuf {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../ffi/include");
    p.canonicalize().unwrap_or(p)
}
