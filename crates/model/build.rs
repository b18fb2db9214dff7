//! Links the binaries of this crate to libtorch without LD_LIBRARY_PATH:
//! torch-sys tells its direct dependents where libtorch lives
//! (`DEP_TCH_LIBTORCH_LIB`); we add it as an rpath for our own tests and pass
//! it on (`links = "neuform_model"`) to crates that build binaries on us.
fn main() {
    println!("cargo:rerun-if-env-changed=DEP_TCH_LIBTORCH_LIB");
    if let Ok(lib) = std::env::var("DEP_TCH_LIBTORCH_LIB") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{lib}");
        println!("cargo:libtorch_lib={lib}");
        if std::env::var_os("CARGO_FEATURE_CUDA").is_some() {
            println!("cargo:rustc-link-arg=-Wl,--no-as-needed");
            println!("cargo:rustc-link-arg=-ltorch_cuda");
            println!("cargo:rustc-link-arg=-Wl,--as-needed");
        }
    }
}
