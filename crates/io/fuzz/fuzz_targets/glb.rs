//! Any bytes into the GLB reader: an error or a model that passes its own validation, never a panic.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(model) = manikin_io::gltf::read_glb(data) {
        model.validate().expect("read_glb validates what it returns");
    }
});
