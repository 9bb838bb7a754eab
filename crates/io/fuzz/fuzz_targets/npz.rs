//! Any bytes into the npz reader: an error or arrays whose data match their shapes, never a panic.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(npz) = manikin_io::npz::Npz::from_bytes(data) {
        for a in npz.arrays.values() {
            assert_eq!(a.len(), a.shape.iter().product::<usize>());
        }
    }
});
