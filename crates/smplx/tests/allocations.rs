//! Memory: a loaded model stays within 1.2× its arrays in f32; a forward pass allocates its outputs plus
//! bounded scratch, nothing per vertex per joint (counted with a wrapping global allocator).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use manikin_smplx::{builtin, LoadOptions, Params};

struct Counting;
static ALLOCATED: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards every call to the system allocator unchanged; only counts the bytes requested.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATED.fetch_add(layout.size(), Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATED.fetch_add(new_size, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn model_and_forward_pass_memory_are_bounded() {
    let npz = builtin::npz();
    let f32_bytes: usize = npz.arrays.values().map(|a| a.len() * 4).sum();
    // Every direction kept: the most a model can hold.
    let model = builtin::model(&LoadOptions {
        num_betas: 300,
        num_expression: 100,
        ..Default::default()
    })
    .unwrap();
    assert!(
        model.memory_bytes() as f64 <= 1.2 * f32_bytes as f64,
        "{} vs {f32_bytes}",
        model.memory_bytes()
    );

    let model = builtin::model(&LoadOptions::default()).unwrap();
    let (nv, nj) = (model.num_vertices(), model.num_joints());
    let params = Params {
        body_pose: vec![0.2; 63],
        betas: vec![0.5; 10],
        ..Default::default()
    };
    let _warm = model.forward(&params).unwrap();
    let before = ALLOCATED.load(Ordering::Relaxed);
    let out = model.forward(&params).unwrap();
    let used = ALLOCATED.load(Ordering::Relaxed) - before;
    let per_vertex = 3 * 4 * nv; // one f32 3-vector per vertex
                                 // Outputs: vertices and v_shaped (2 per-vertex buffers); scratch: the shaped mesh twice. No V × J buffer.
    assert!(
        used <= 5 * per_vertex + 64 * 1024,
        "{used} bytes allocated, {per_vertex} per vertex buffer"
    );
    assert!(
        used < nv * nj * 4,
        "a per-vertex-per-joint buffer would be {} bytes",
        nv * nj * 4
    );
    assert_eq!(out.vertices.len(), nv);
}
