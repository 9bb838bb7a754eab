//! Generates burn code (`.rs`) and weights (`.bpk`, stored in half precision) from ONNX files.
//!
//!     cargo run --release -- OUT_DIR model.onnx...
use burn_onnx::{LoadStrategy, ModelGen};
use burn_pack::{Bytes, DType, Reader, Tensor, Writer};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (out, inputs) = (&args[1], &args[2..]);
    let mut generator = ModelGen::new();
    for input in inputs {
        generator.input(input);
    }
    generator.out_dir(out).load_strategy(LoadStrategy::None).development(false).run_from_cli();
    for input in inputs {
        let stem = std::path::Path::new(input).file_stem().unwrap().to_str().unwrap();
        let path = format!("{out}/{stem}.bpk");
        let reader = Reader::from_file(&path).expect("read the generated weights");
        let metadata = reader.metadata().clone();
        // The MediaPipe weights are fp16 at the source: storing them fp16 loses nothing.
        let tensors = reader
            .into_tensors()
            .expect("tensors")
            .into_iter()
            .map(|t| {
                let (name, dtype, shape, id, bytes) = t.into_parts().expect("bytes");
                if dtype != DType::F32 {
                    return Tensor::new(name, dtype, shape, id, bytes);
                }
                let half: Vec<u8> = bytes
                    .chunks_exact(4)
                    .flat_map(|b| half::f16::from_f32(f32::from_le_bytes([b[0], b[1], b[2], b[3]])).to_le_bytes())
                    .collect();
                Tensor::new(name, DType::F16, shape, id, Bytes::from_bytes_vec(half))
            })
            .collect();
        let mut writer = Writer::new(tensors).overwrite(true);
        for (k, v) in &metadata {
            writer = writer.with_metadata(k, v);
        }
        writer.write_to_file(&path).expect("write the half-precision weights");
        println!("{path}: half precision");
    }
}
