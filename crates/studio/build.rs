//! An rpath to libtorch for this crate's test binaries (the API test runs
//! the networks in process), from the path neuform-model's build script
//! passes on (`links = "neuform_model"`).
fn main() {
    println!("cargo:rerun-if-env-changed=DEP_NEUFORM_MODEL_LIBTORCH_LIB");
    if let Ok(lib) = std::env::var("DEP_NEUFORM_MODEL_LIBTORCH_LIB") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{lib}");
        if std::env::var_os("CARGO_FEATURE_CUDA").is_some() {
            println!("cargo:rustc-link-arg=-Wl,--no-as-needed");
            println!("cargo:rustc-link-arg=-ltorch_cuda");
            println!("cargo:rustc-link-arg=-Wl,--as-needed");
        }
    }
}
