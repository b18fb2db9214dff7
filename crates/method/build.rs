//! An rpath to libtorch for this crate's test binaries (see crates/cli/build.rs).
fn main() {
    println!("cargo:rerun-if-env-changed=DEP_NEUFORM_MODEL_LIBTORCH_LIB");
    if let Ok(lib) = std::env::var("DEP_NEUFORM_MODEL_LIBTORCH_LIB") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{lib}");
    }
}
