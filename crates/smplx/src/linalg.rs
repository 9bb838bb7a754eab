//! The dense products of the forward pass (blend shapes and pose correctives) on direction matrices stored in
//! panels of 16 rows, the layout both the one-body and the many-body kernels stream and vectorise over; and
//! the skinning loop.

use std::mem::MaybeUninit;

use crate::sparse::Chunked;
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
use crate::sparse::CHUNK;

/// Rows per panel: one 512-bit register of f32.
pub(crate) const PANEL: usize = 16;
/// Panels per register tile of the many-body kernel (3 panels × 8 bodies = 24 accumulators).
const TILE_PANELS: usize = 3;
/// Bodies per register tile of the many-body kernel.
const TILE_BODIES: usize = 8;
/// Columns per block of the many-body kernel: 3 panels × 128 columns × 64 bytes = 24 KiB stay in L1.
const TILE_COLUMNS: usize = 128;
/// Panels per parallel task of the one-body kernel (2 MiB of a 506-column matrix).
const GEMV_TASK_PANELS: usize = 64;
/// Panels per parallel task (a multiple of [`TILE_PANELS`]): enough tasks to balance two or more threads, few
/// enough to stay cheap.
const TASK_PANELS: usize = 30;

/// A `rows × cols` matrix (rows = mesh coordinates, cols = directions) in panels of [`PANEL`] rows: panel `p`
/// holds `cols × 16` values, entry `[k][i]` being row `16p + i`, column `k`; rows past the last are zero.
///
/// A product with one coefficient vector streams the panels once with one broadcast multiply-add per 16 rows;
/// with many it keeps a few panels in cache and registers while every body's coefficients pass over them, and
/// each result register is 16 consecutive rows of one body's output (no transposition).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Panels {
    rows: usize,
    cols: usize,
    /// The instruction set the products use, chosen when the matrix is packed.
    kernel: Kernel,
    /// Whole panel columns, cache-line aligned so that no load straddles two lines.
    data: Lines,
}

/// One panel column: 16 f32, one 64-byte cache line.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(64))]
struct Line([f32; PANEL]);

// SAFETY: `Line` is 16 f32 with the size of its alignment (64 bytes): no padding, every bit pattern valid.
unsafe impl bytemuck::Zeroable for Line {}
// SAFETY: as above.
unsafe impl bytemuck::Pod for Line {}

/// Bytes of a huge page (x86-64 and AArch64 Linux).
const HUGE_PAGE: usize = 2 << 20;

/// Zero-initialised panel columns in one allocation. From [`HUGE_PAGE`] up it is aligned to huge pages and, on
/// Linux, marked for transparent huge pages before anything touches it: the one-body product streams the whole
/// matrix, and with 4 KiB pages the page walks cost a fifth of that stream (2.7 → 2.2 ms for 61 MB here).
struct Lines {
    ptr: std::ptr::NonNull<Line>,
    len: usize,
}

// SAFETY: `Lines` owns its values like a `Vec<Line>` (no shared state, no interior mutability).
unsafe impl Send for Lines {}
// SAFETY: as above.
unsafe impl Sync for Lines {}

impl Lines {
    fn zeroed(len: usize) -> Self {
        let Some(layout) = Self::layout(len) else {
            return Self {
                ptr: std::ptr::NonNull::dangling(),
                len: 0,
            };
        };
        // SAFETY: `layout` has a non-zero size.
        let ptr = unsafe { std::alloc::alloc(layout) }.cast::<Line>();
        let Some(ptr) = std::ptr::NonNull::new(ptr) else {
            std::alloc::handle_alloc_error(layout)
        };
        #[cfg(target_os = "linux")]
        if layout.align() == HUGE_PAGE {
            // A hint: where transparent huge pages are off it fails or does nothing, and 4 KiB pages serve.
            // SAFETY: the range is the allocation just made.
            unsafe { libc::madvise(ptr.as_ptr().cast(), layout.size(), libc::MADV_HUGEPAGE) };
        }
        // SAFETY: the allocation holds `len` lines; all-zero bits are a valid `Line`.
        unsafe { ptr.as_ptr().write_bytes(0, len) };
        Self { ptr, len }
    }

    /// The allocation's layout (`None` when empty).
    fn layout(len: usize) -> Option<std::alloc::Layout> {
        let layout = std::alloc::Layout::array::<Line>(len).expect("matrix size overflows memory");
        match layout.size() {
            0 => None,
            n if n >= HUGE_PAGE => Some(layout.align_to(HUGE_PAGE).expect("huge page alignment")),
            _ => Some(layout),
        }
    }
}

impl Drop for Lines {
    fn drop(&mut self) {
        if let Some(layout) = Self::layout(self.len) {
            // SAFETY: allocated in `zeroed` with this layout.
            unsafe { std::alloc::dealloc(self.ptr.as_ptr().cast(), layout) };
        }
    }
}

impl std::ops::Deref for Lines {
    type Target = [Line];
    fn deref(&self) -> &[Line] {
        // SAFETY: `len` initialised lines (or a dangling pointer with length 0).
        unsafe { std::slice::from_raw_parts(self.ptr.as_ptr(), self.len) }
    }
}

impl std::ops::DerefMut for Lines {
    fn deref_mut(&mut self) -> &mut [Line] {
        // SAFETY: as above, borrowed uniquely.
        unsafe { std::slice::from_raw_parts_mut(self.ptr.as_ptr(), self.len) }
    }
}

impl Clone for Lines {
    fn clone(&self) -> Self {
        let mut copy = Self::zeroed(self.len);
        copy.copy_from_slice(self);
        copy
    }
}

impl PartialEq for Lines {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl std::fmt::Debug for Lines {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Lines({} panel columns)", self.len)
    }
}

impl Panels {
    /// Packs row-major blocks side by side: `parts[i]` is `rows × cols_i`, its columns follow those of the
    /// blocks before it; the products will run with `kernel`.
    pub(crate) fn side_by_side(rows: usize, parts: &[(&[f32], usize)], kernel: Kernel) -> Self {
        let cols: usize = parts.iter().map(|p| p.1).sum();
        let mut data = Lines::zeroed(rows.div_ceil(PANEL) * cols);
        let mut c0 = 0;
        for &(m, n) in parts {
            assert_eq!(m.len(), rows * n, "row-major block of the wrong size");
            for (r, row) in m.chunks_exact(n.max(1)).enumerate().take(rows) {
                let (p, i) = (r / PANEL, r % PANEL);
                for (k, &x) in row.iter().enumerate() {
                    data[p * cols + c0 + k].0[i] = x;
                }
            }
            c0 += n;
        }
        Self {
            rows,
            cols,
            kernel,
            data,
        }
    }

    /// The instruction set the products run with.
    pub(crate) fn kernel(&self) -> Kernel {
        self.kernel
    }

    /// Entry `(r, k)`.
    #[inline]
    pub(crate) fn get(&self, r: usize, k: usize) -> f32 {
        debug_assert!(r < self.rows && k < self.cols);
        self.data[(r / PANEL) * self.cols + k].0[r % PANEL]
    }

    /// Stored values (padding included).
    pub(crate) fn len(&self) -> usize {
        self.data.len() * PANEL
    }

    /// The stored values, panel after panel.
    fn values(&self) -> &[f32] {
        bytemuck::cast_slice(&self.data)
    }

    /// For every body `b` with coefficients `c = coeffs[b·ldc..][..kc]`, every row `r`:
    /// `first[b][r] = base[r] + Σ_{k < split} self[r][k] · c[k]` and `all[b][r] = base[r] + Σ_{k < kc} …`,
    /// in one pass (each output written once: every row of every output is initialised on return, none read).
    /// Columns whose coefficient is zero for every body are skipped.
    ///
    /// The matrix's [`Kernel`]: intrinsics tiles for AVX-512, AVX2/FMA or NEON, else plain loops left to the
    /// compiler's vectoriser. Row ranges run in parallel with `rayon`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn blend(
        &self,
        base: &[f32],
        coeffs: &[f32],
        ldc: usize,
        split: usize,
        kc: usize,
        first: &mut [&mut [MaybeUninit<f32>]],
        all: &mut [&mut [MaybeUninit<f32>]],
    ) {
        let bodies = all.len();
        if bodies == 0 || self.rows == 0 {
            return;
        }
        assert!(
            split <= kc && kc <= self.cols && kc <= ldc,
            "columns out of range"
        );
        assert!(
            coeffs.len() >= (bodies - 1) * ldc + kc,
            "coefficients too small"
        );
        assert!(
            base.len() == self.rows
                && first.len() == bodies
                && first.iter().chain(all.iter()).all(|o| o.len() == self.rows),
            "outputs differ from the rows"
        );
        if kc == 0 {
            for (f, o) in first.iter_mut().zip(all.iter_mut()) {
                for ((f, o), &b) in f.iter_mut().zip(o.iter_mut()).zip(base) {
                    f.write(b);
                    o.write(b);
                }
            }
            return;
        }
        // One body: the streaming kernel. Several: coefficients in groups of TILE_BODIES bodies,
        // `packed[g][k][j]`, zero past the last body, for the tiled kernel.
        let (task_panels, packed) = if bodies == 1 {
            (GEMV_TASK_PANELS, Vec::new())
        } else {
            let groups = bodies.div_ceil(TILE_BODIES);
            let mut packed = vec![0.0f32; groups * kc * TILE_BODIES];
            for (b, c) in coeffs.chunks(ldc).take(bodies).enumerate() {
                let (g, j) = (b / TILE_BODIES, b % TILE_BODIES);
                for (k, &x) in c[..kc].iter().enumerate() {
                    packed[(g * kc + k) * TILE_BODIES + j] = x;
                }
            }
            (TASK_PANELS, packed)
        };
        // Task t owns panels t·task_panels.. (those rows of every body's outputs); tasks run in parallel, so
        // even one body's stream is fetched by every thread.
        let task_rows = task_panels * PANEL;
        let mut tasks: Vec<Task> = base
            .chunks(task_rows)
            .map(|base| Task {
                base,
                first: Vec::with_capacity(bodies),
                all: Vec::with_capacity(bodies),
            })
            .collect();
        for (f, o) in first.iter_mut().zip(all.iter_mut()) {
            for ((t, f), o) in tasks
                .iter_mut()
                .zip(f.chunks_mut(task_rows))
                .zip(o.chunks_mut(task_rows))
            {
                t.first.push(f);
                t.all.push(o);
            }
        }
        let runs = Runs::new(coeffs, ldc, bodies, split, kc);
        let (kernel, packed, runs) = (self.kernel, &packed, &runs);
        let run = |(t, mut task): (usize, Task)| {
            let p0 = t * task_panels;
            if bodies == 1 {
                let (f, o) = (&mut *task.first[0], &mut *task.all[0]);
                kernel.gemv(self, p0, &coeffs[..kc], runs, task.base, f, o)
            } else {
                kernel.gemm(self, packed, runs, split, kc, p0, task)
            }
        };
        #[cfg(feature = "rayon")]
        {
            use rayon::prelude::*;
            tasks.into_par_iter().enumerate().for_each(run);
        }
        #[cfg(not(feature = "rayon"))]
        tasks.into_iter().enumerate().for_each(run);
    }
}

/// One parallel task of [`Panels::blend`]: a range of rows of the base and of every body's outputs.
struct Task<'a> {
    base: &'a [f32],
    first: Vec<&'a mut [MaybeUninit<f32>]>,
    all: Vec<&'a mut [MaybeUninit<f32>]>,
}

/// One group of [`TILE_BODIES`] bodies of a [`Task`]: its index, its packed coefficients and its rows of both
/// outputs.
type Group<'s, 'a> = (
    usize,
    &'s [f32],
    &'s mut [&'a mut [MaybeUninit<f32>]],
    &'s mut [&'a mut [MaybeUninit<f32>]],
);

impl<'a> Task<'a> {
    /// The task's bodies in groups, with their coefficients from `packed` (`kc` × [`TILE_BODIES`] per group).
    fn groups<'s>(
        &'s mut self,
        packed: &'s [f32],
        kc: usize,
    ) -> impl Iterator<Item = Group<'s, 'a>> + 's {
        let group = kc * TILE_BODIES;
        self.first
            .chunks_mut(TILE_BODIES)
            .zip(self.all.chunks_mut(TILE_BODIES))
            .enumerate()
            .map(move |(g, (fs, os))| (g, &packed[g * group..(g + 1) * group], fs, os))
    }
}

/// The columns a blend sums: runs of columns whose coefficient is non-zero for some body, those before the
/// split column and those after it. A joint left at rest has an all-zero pose feature, so its nine pose
/// corrective columns are neither read nor multiplied (zero eyes skip 18 of 506; flat hands 270).
#[derive(Clone, Debug, Default, PartialEq)]
struct Runs {
    head: Vec<std::ops::Range<usize>>,
    tail: Vec<std::ops::Range<usize>>,
}

impl Runs {
    /// The runs of `coeffs[b·ldc + k] != 0` for some body `b`, over `k < kc`, split at `split`.
    fn new(coeffs: &[f32], ldc: usize, bodies: usize, split: usize, kc: usize) -> Self {
        let mut runs = Self::default();
        for k in 0..kc {
            if (0..bodies).all(|b| coeffs[b * ldc + k] == 0.0) {
                continue;
            }
            let side = if k < split {
                &mut runs.head
            } else {
                &mut runs.tail
            };
            match side.last_mut() {
                Some(r) if r.end == k => r.end += 1,
                _ => side.push(k..k + 1),
            }
        }
        runs
    }

    /// One past the last column summed (0 when none is).
    fn end(&self) -> usize {
        self.tail.last().or(self.head.last()).map_or(0, |r| r.end)
    }
}

/// A register tile's results: panel `q`, body `j` at `[q·TILE_BODIES + j]`.
type Tile = [[f32; PANEL]; TILE_PANELS * TILE_BODIES];

/// A group's sums between the column blocks of the intrinsics tiles: `[panel][body][row]`.
type Partial = [[[f32; PANEL]; TILE_BODIES]; TILE_PANELS];

/// An intrinsics tile ([`tile_avx512`], [`tile_avx2`], [`tile_neon`]) for one panel count.
///
/// # Safety
/// The CPU runs the kernel's instruction set, and the slices are as [`tile_avx512`] asserts.
type TileFn = unsafe fn(
    &[f32],
    usize,
    &[f32],
    std::ops::Range<usize>,
    &Runs,
    usize,
    usize,
    &mut Partial,
    &[f32],
    usize,
    &mut [&mut [MaybeUninit<f32>]],
    &mut [&mut [MaybeUninit<f32>]],
);

/// The instruction set of the forward pass's dense products (blend shapes, pose correctives) and skinning,
/// chosen when a model is loaded ([`LoadOptions::simd`](crate::LoadOptions::simd)).
///
/// [`Simd::Auto`] (the default) takes the widest the CPU runs. Naming one forces it, so that tests and
/// benchmarks can run every path a CPU has ([`Simd::available`]); every path computes the same sums to float
/// rounding.
///
/// # Example
/// ```
/// use manikin_smplx::{builtin, LoadOptions, Simd};
/// for simd in Simd::available() {
///     let model = builtin::model(&LoadOptions { simd, ..Default::default() })?;
///     assert_eq!(model.simd(), simd);
/// }
/// # Ok::<(), manikin_smplx::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Simd {
    /// The widest path this CPU runs: AVX-512, else AVX2 with FMA (x86-64); NEON (AArch64); else plain loops.
    #[default]
    Auto,
    /// Plain loops, vectorised by the compiler for the build's baseline target features.
    Plain,
    /// AVX2 and FMA intrinsics (x86-64, checked at run time).
    Avx2,
    /// AVX-512F intrinsics (x86-64, checked at run time).
    Avx512,
    /// NEON intrinsics (AArch64, where NEON is always present).
    Neon,
}

impl Simd {
    /// Every variant, `Auto` first, then narrowest to widest.
    const ALL: [Self; 5] = [
        Self::Auto,
        Self::Plain,
        Self::Avx2,
        Self::Avx512,
        Self::Neon,
    ];

    /// Every path this CPU runs, narrowest first ([`Simd::Plain`] always; never [`Simd::Auto`]).
    pub fn available() -> Vec<Self> {
        Self::ALL[1..]
            .iter()
            .copied()
            .filter(|s| s.kernel().is_some())
            .collect()
    }

    /// Whether this CPU runs the path ([`Simd::Auto`] always).
    pub fn is_available(self) -> bool {
        self.kernel().is_some()
    }

    /// The lower-case name (`auto`, `plain`, `avx2`, `avx512`, `neon`), as [`FromStr`](std::str::FromStr) reads it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::Plain => "plain",
            Self::Avx2 => "avx2",
            Self::Avx512 => "avx512",
            Self::Neon => "neon",
        }
    }

    /// The kernel this names on this CPU, `None` when the CPU cannot run it.
    pub(crate) fn kernel(self) -> Option<Kernel> {
        match self {
            Self::Auto => Some(Kernel::detect()),
            Self::Plain => Some(Kernel::Plain),
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 if Kernel::has_avx2() => Some(Kernel::Avx2),
            #[cfg(target_arch = "x86_64")]
            Self::Avx512 if Kernel::has_avx512() => Some(Kernel::Avx512),
            #[cfg(target_arch = "aarch64")]
            Self::Neon => Some(Kernel::Neon),
            _ => None,
        }
    }
}

impl std::fmt::Display for Simd {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Simd {
    type Err = crate::Error;

    /// One of the names [`Simd::name`] gives, in any case.
    fn from_str(s: &str) -> crate::Result<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| crate::Error::Unknown {
                what: "SIMD path (auto, plain, avx2, avx512, neon)",
                name: s.to_string(),
            })
    }
}

/// The instruction set a matrix's products and the skinning loop run with (a [`Simd`] resolved on this CPU).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Kernel {
    /// Plain loops (the compiler's baseline vectorisation).
    Plain,
    /// AVX2/FMA: the one-body stream as plain loops compiled for AVX2, the tiles and skinning in intrinsics.
    #[cfg(target_arch = "x86_64")]
    Avx2,
    /// AVX-512 intrinsics.
    #[cfg(target_arch = "x86_64")]
    Avx512,
    /// NEON intrinsics for the tiles and skinning; the one-body stream as plain loops (NEON is the baseline).
    #[cfg(target_arch = "aarch64")]
    Neon,
}

impl Kernel {
    /// The [`Simd`] this kernel is.
    pub(crate) fn simd(self) -> Simd {
        match self {
            Self::Plain => Simd::Plain,
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 => Simd::Avx2,
            #[cfg(target_arch = "x86_64")]
            Self::Avx512 => Simd::Avx512,
            #[cfg(target_arch = "aarch64")]
            Self::Neon => Simd::Neon,
        }
    }

    #[cfg(target_arch = "x86_64")]
    fn has_avx512() -> bool {
        std::arch::is_x86_feature_detected!("avx512f")
    }

    #[cfg(target_arch = "x86_64")]
    fn has_avx2() -> bool {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }

    fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if Self::has_avx512() {
                return Self::Avx512;
            }
            if Self::has_avx2() {
                return Self::Avx2;
            }
        }
        #[cfg(target_arch = "aarch64")]
        return Self::Neon;
        #[allow(unreachable_code)]
        Self::Plain
    }

    /// [`Panels::blend`] for one body and the rows `base` covers from panel `p0` on.
    #[allow(clippy::too_many_arguments)]
    fn gemv(
        self,
        m: &Panels,
        p0: usize,
        x: &[f32],
        runs: &Runs,
        base: &[f32],
        first: &mut [MaybeUninit<f32>],
        all: &mut [MaybeUninit<f32>],
    ) {
        let (panels, cols) = (&m.values()[p0 * m.cols * PANEL..], m.cols);
        match self {
            Self::Plain => gemv_plain(panels, cols, x, runs, base, first, all),
            // SAFETY: detect() found the CPU features these functions are compiled for.
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 => unsafe { gemv_avx2(panels, cols, x, runs, base, first, all) },
            #[cfg(target_arch = "x86_64")]
            Self::Avx512 => unsafe { gemv_avx512(panels, cols, x, runs, base, first, all) },
            // NEON is AArch64's baseline: the compiler already vectorises the plain stream with it.
            #[cfg(target_arch = "aarch64")]
            Self::Neon => gemv_plain(panels, cols, x, runs, base, first, all),
        }
    }

    /// The intrinsics tile for `np` panels ([`TileFn`]), `None` for the plain loops.
    fn tile(self, np: usize) -> Option<TileFn> {
        match self {
            Self::Plain => None,
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 => Some(match np {
                3 => tile_avx2::<3> as TileFn,
                2 => tile_avx2::<2>,
                _ => tile_avx2::<1>,
            }),
            #[cfg(target_arch = "x86_64")]
            Self::Avx512 => Some(match np {
                3 => tile_avx512::<3> as TileFn,
                2 => tile_avx512::<2>,
                _ => tile_avx512::<1>,
            }),
            #[cfg(target_arch = "aarch64")]
            Self::Neon => Some(match np {
                3 => tile_neon::<3> as TileFn,
                2 => tile_neon::<2>,
                _ => tile_neon::<1>,
            }),
        }
    }

    /// [`Panels::blend`] for the panels from `p0` on that `task` covers; `packed` holds the bodies'
    /// coefficients in groups.
    #[allow(clippy::too_many_arguments)]
    fn gemm(
        self,
        m: &Panels,
        packed: &[f32],
        runs: &Runs,
        split: usize,
        kc: usize,
        p0: usize,
        mut task: Task,
    ) {
        let n = task.base.len();
        let panels = n.div_ceil(PANEL);
        let stride = m.cols * PANEL;
        assert!(
            (p0 + panels) * stride <= m.len()
                && packed.len() >= task.all.len().div_ceil(TILE_BODIES) * kc * TILE_BODIES
        );
        let (mut first, mut all) = (
            [[0.0f32; PANEL]; TILE_PANELS * TILE_BODIES],
            [[0.0f32; PANEL]; TILE_PANELS * TILE_BODIES],
        );
        let groups = task.all.len().div_ceil(TILE_BODIES);
        let mut partial: Vec<Partial> = vec![[[[0.0; PANEL]; TILE_BODIES]; TILE_PANELS]; groups];
        let mut p = 0;
        while p < panels {
            let np = (panels - p).min(TILE_PANELS);
            let d = &m.values()[(p0 + p) * stride..];
            let start = PANEL * p;
            let base = &task.base[start..];
            if let Some(tile) = self.tile(np) {
                // Columns in blocks whose panels stay in L1 while every group of bodies passes over them.
                for k0 in (0..kc).step_by(TILE_COLUMNS) {
                    let ks = k0..(k0 + TILE_COLUMNS).min(kc);
                    for (g, a, fs, os) in task.groups(packed, kc) {
                        // SAFETY: the kernel's CPU features were found when it was chosen (`Simd::kernel`);
                        // `d` holds np panels of `stride` values (asserted above: p0 + p + np ≤ p0 + panels),
                        // `a` kc × TILE_BODIES values, and every output and `base` hold the np panels' rows
                        // from `start` on.
                        unsafe {
                            tile(
                                d,
                                stride,
                                a,
                                ks.clone(),
                                runs,
                                split,
                                kc,
                                &mut partial[g],
                                base,
                                start,
                                fs,
                                os,
                            )
                        }
                    }
                }
                p += np;
                continue;
            }
            for (_, a, fs, os) in task.groups(packed, kc) {
                tile_plain(d, stride, np, a, runs, &mut first, &mut all);
                for q in 0..np {
                    let rows = PANEL * q..(PANEL * (q + 1)).min(base.len());
                    for (j, (f, o)) in fs.iter_mut().zip(os.iter_mut()).enumerate() {
                        let (tf, to) = (&first[q * TILE_BODIES + j], &all[q * TILE_BODIES + j]);
                        for (i, r) in rows.clone().enumerate() {
                            f[start + r].write(base[r] + tf[i]);
                            o[start + r].write(base[r] + to[i]);
                        }
                    }
                }
            }
            p += np;
        }
    }
}

/// One body: `first[r] = base[r] + Σ_{k in runs.head} m[r][k] · x[k]` and `all[r]` the same over both run lists,
/// in one pass; four independent sums over `k` per panel, so the adds do not wait on each other.
#[inline(always)]
fn gemv_plain(
    panels: &[f32],
    cols: usize,
    x: &[f32],
    runs: &Runs,
    base: &[f32],
    first: &mut [MaybeUninit<f32>],
    all: &mut [MaybeUninit<f32>],
) {
    let sum = |panel: &[f32], runs: &[std::ops::Range<usize>]| -> [f32; PANEL] {
        let mut sums = [[0.0f32; PANEL]; 4];
        for r in runs {
            let mut cs = panel[r.start * PANEL..r.end * PANEL].chunks_exact(4 * PANEL);
            let mut xs = x[r.clone()].chunks_exact(4);
            for (c, xk) in (&mut cs).zip(&mut xs) {
                for (u, s) in sums.iter_mut().enumerate() {
                    for (s, &d) in s.iter_mut().zip(&c[u * PANEL..(u + 1) * PANEL]) {
                        *s += d * xk[u];
                    }
                }
            }
            for (c, &xk) in cs.remainder().chunks_exact(PANEL).zip(xs.remainder()) {
                for (s, &d) in sums[0].iter_mut().zip(c) {
                    *s += d * xk;
                }
            }
        }
        std::array::from_fn(|i| (sums[0][i] + sums[1][i]) + (sums[2][i] + sums[3][i]))
    };
    for (((panel, base), f), o) in panels
        .chunks_exact(cols * PANEL)
        .zip(base.chunks(PANEL))
        .zip(first.chunks_mut(PANEL))
        .zip(all.chunks_mut(PANEL))
    {
        let (a, b) = (sum(panel, &runs.head), sum(panel, &runs.tail));
        for (i, ((f, o), x)) in f.iter_mut().zip(o.iter_mut()).zip(base).enumerate() {
            f.write(x + a[i]);
            o.write(x + (a[i] + b[i]));
        }
    }
}

/// [`gemv_plain`] with AVX2/FMA intrinsics: two 256-bit registers per panel and column, four columns at a time
/// into independent sums.
///
/// # Safety
/// The CPU has AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn gemv_avx2(
    panels: &[f32],
    cols: usize,
    x: &[f32],
    runs: &Runs,
    base: &[f32],
    first: &mut [MaybeUninit<f32>],
    all: &mut [MaybeUninit<f32>],
) {
    use std::arch::x86_64::*;
    let (kc, n) = (x.len(), base.len());
    assert!(
        runs.end() <= kc
            && kc <= cols
            && panels.len() >= n.div_ceil(PANEL) * cols * PANEL
            && first.len() == n
            && all.len() == n
    );
    for (pi, panel) in panels
        .chunks_exact(cols * PANEL)
        .take(n.div_ceil(PANEL))
        .enumerate()
    {
        let p = panel.as_ptr();
        // Σ over the columns of `runs` of this panel (rows 0–7, 8–15): four independent pairs of sums.
        // SAFETY: the panel holds cols ≥ kc ≥ runs.end() columns of 16 values.
        let sum = |runs: &[std::ops::Range<usize>]| unsafe {
            let mut s = [_mm256_setzero_ps(); 8];
            for r in runs {
                let (mut k, to) = (r.start, r.end);
                while k + 4 <= to {
                    for u in 0..4 {
                        let c = p.add((k + u) * PANEL);
                        let w = _mm256_set1_ps(x[k + u]);
                        s[2 * u] = _mm256_fmadd_ps(_mm256_loadu_ps(c), w, s[2 * u]);
                        s[2 * u + 1] = _mm256_fmadd_ps(_mm256_loadu_ps(c.add(8)), w, s[2 * u + 1]);
                    }
                    k += 4;
                }
                while k < to {
                    let c = p.add(k * PANEL);
                    let w = _mm256_set1_ps(x[k]);
                    s[0] = _mm256_fmadd_ps(_mm256_loadu_ps(c), w, s[0]);
                    s[1] = _mm256_fmadd_ps(_mm256_loadu_ps(c.add(8)), w, s[1]);
                    k += 1;
                }
            }
            let half = |h: usize| {
                _mm256_add_ps(
                    _mm256_add_ps(s[h], s[2 + h]),
                    _mm256_add_ps(s[4 + h], s[6 + h]),
                )
            };
            let mut out = [0.0f32; PANEL];
            _mm256_storeu_ps(out.as_mut_ptr(), half(0));
            _mm256_storeu_ps(out.as_mut_ptr().add(8), half(1));
            out
        };
        let (a, b) = (sum(&runs.head), sum(&runs.tail));
        let r = pi * PANEL;
        let rows = r..(r + PANEL).min(n);
        for (i, ((f, o), &v)) in first[rows.clone()]
            .iter_mut()
            .zip(&mut all[rows.clone()])
            .zip(&base[rows])
            .enumerate()
        {
            f.write(v + a[i]);
            o.write(v + (a[i] + b[i]));
        }
    }
}

/// [`gemv_plain`] with intrinsics: one 512-bit register per panel and column.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn gemv_avx512(
    panels: &[f32],
    cols: usize,
    x: &[f32],
    runs: &Runs,
    base: &[f32],
    first: &mut [MaybeUninit<f32>],
    all: &mut [MaybeUninit<f32>],
) {
    use std::arch::x86_64::*;
    let (kc, n) = (x.len(), base.len());
    assert!(
        runs.end() <= kc
            && kc <= cols
            && panels.len() >= n.div_ceil(PANEL) * cols * PANEL
            && first.len() == n
            && all.len() == n
    );
    for (pi, panel) in panels
        .chunks_exact(cols * PANEL)
        .take(n.div_ceil(PANEL))
        .enumerate()
    {
        let p = panel.as_ptr();
        // Σ over the columns of `runs` of this panel: four independent sums, so the adds do not wait on each
        // other.
        // SAFETY: the panel holds cols ≥ kc ≥ runs.end() columns of 16 values.
        let sum = |runs: &[std::ops::Range<usize>]| unsafe {
            let mut s = [_mm512_setzero_ps(); 4];
            for r in runs {
                let (mut k, to) = (r.start, r.end);
                while k + 4 <= to {
                    for (u, s) in s.iter_mut().enumerate() {
                        *s = _mm512_fmadd_ps(
                            _mm512_loadu_ps(p.add((k + u) * PANEL)),
                            _mm512_set1_ps(x[k + u]),
                            *s,
                        );
                    }
                    k += 4;
                }
                while k < to {
                    s[0] = _mm512_fmadd_ps(
                        _mm512_loadu_ps(p.add(k * PANEL)),
                        _mm512_set1_ps(x[k]),
                        s[0],
                    );
                    k += 1;
                }
            }
            _mm512_add_ps(_mm512_add_ps(s[0], s[1]), _mm512_add_ps(s[2], s[3]))
        };
        let (a, b) = (sum(&runs.head), sum(&runs.tail));
        let r = pi * PANEL;
        let count = (n - r).min(PANEL);
        let mask: __mmask16 = if count == PANEL {
            u16::MAX
        } else {
            (1u16 << count) - 1
        };
        // SAFETY: the lanes the mask keeps are rows r..r + count < n of base and both outputs.
        unsafe {
            let v = _mm512_maskz_loadu_ps(mask, base.as_ptr().add(r));
            _mm512_mask_storeu_ps(first.as_mut_ptr().add(r).cast(), mask, _mm512_add_ps(v, a));
            _mm512_mask_storeu_ps(
                all.as_mut_ptr().add(r).cast(),
                mask,
                _mm512_add_ps(v, _mm512_add_ps(a, b)),
            );
        }
    }
}

/// `all[q·TILE_BODIES + j][i] = Σ_k d[q·stride + 16k + i] · a[TILE_BODIES·k + j]` over the columns of both
/// run lists for `np` panels `q` and every body `j` of the group, and `first` the same sum over `runs.head`.
#[inline(always)]
fn tile_plain(
    d: &[f32],
    stride: usize,
    np: usize,
    a: &[f32],
    runs: &Runs,
    first: &mut Tile,
    all: &mut Tile,
) {
    for q in 0..np {
        let panel = &d[q * stride..q * stride + runs.end() * PANEL];
        let mut acc = [[0.0f32; PANEL]; TILE_BODIES];
        let add = |acc: &mut [[f32; PANEL]; TILE_BODIES], runs: &[std::ops::Range<usize>]| {
            for k in runs.iter().flat_map(|r| r.clone()) {
                let (col, ak) = (
                    &panel[k * PANEL..(k + 1) * PANEL],
                    &a[k * TILE_BODIES..(k + 1) * TILE_BODIES],
                );
                for (acc, &x) in acc.iter_mut().zip(ak) {
                    for (s, &v) in acc.iter_mut().zip(col) {
                        *s += v * x;
                    }
                }
            }
        };
        add(&mut acc, &runs.head);
        first[q * TILE_BODIES..(q + 1) * TILE_BODIES].copy_from_slice(&acc);
        add(&mut acc, &runs.tail);
        all[q * TILE_BODIES..(q + 1) * TILE_BODIES].copy_from_slice(&acc);
    }
}

/// [`tile_plain`] for `NP` panels and the columns `ks` with intrinsics, writing `base + sum` straight into the
/// outputs once the sums are complete (`first` at column `split`, `all` at `kc`) and keeping them in `partial`
/// between column blocks: NP × 8 accumulators; per column, NP panel loads and 8 broadcast coefficients feed
/// NP × 8 multiply-adds.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[allow(clippy::too_many_arguments)]
unsafe fn tile_avx512<const NP: usize>(
    d: &[f32],
    stride: usize,
    a: &[f32],
    ks: std::ops::Range<usize>,
    runs: &Runs,
    split: usize,
    kc: usize,
    partial: &mut Partial,
    base: &[f32],
    start: usize,
    first: &mut [&mut [MaybeUninit<f32>]],
    all: &mut [&mut [MaybeUninit<f32>]],
) {
    use std::arch::x86_64::*;
    assert!(
        NP <= TILE_PANELS
            && (NP - 1) * stride + kc * PANEL <= d.len()
            && a.len() >= kc * TILE_BODIES
    );
    assert!(ks.end <= kc && split <= kc && runs.end() <= kc);
    assert!(
        base.len() > PANEL * (NP - 1)
            && first.len() <= TILE_BODIES
            && first.len() == all.len()
            && first
                .iter()
                .chain(all.iter())
                .all(|o| o.len() >= start + base.len())
    );

    /// `out[j][start + 16q + i] = base[16q + i] + acc[q][j][i]` for the rows `base` has (masked in the last).
    #[inline(always)]
    fn write<const NP: usize>(
        acc: &[[[f32; PANEL]; TILE_BODIES]],
        base: &[f32],
        start: usize,
        outs: &mut [&mut [MaybeUninit<f32>]],
    ) {
        for (q, acc) in acc.iter().take(NP).enumerate() {
            let count = (base.len() - PANEL * q).min(PANEL);
            let mask: __mmask16 = if count == PANEL {
                u16::MAX
            } else {
                (1u16 << count) - 1
            };
            // SAFETY: the lanes the mask keeps are rows 16q.. of `base` and start + 16q.. of each output, all in
            // bounds (asserted by the caller); masked-out lanes are not touched.
            unsafe {
                let b = _mm512_maskz_loadu_ps(mask, base.as_ptr().add(PANEL * q));
                for (acc, out) in acc.iter().zip(outs.iter_mut()) {
                    _mm512_mask_storeu_ps(
                        out.as_mut_ptr().add(start + PANEL * q).cast(),
                        mask,
                        _mm512_add_ps(b, _mm512_loadu_ps(acc.as_ptr())),
                    );
                }
            }
        }
    }

    // The sums live in `partial` between column blocks; within a block the compiler keeps them in registers
    // (`partial` is borrowed uniquely, so nothing else in the loop can touch it).
    let (dp, ap) = (d.as_ptr(), a.as_ptr());
    if ks.start == 0 {
        *partial = [[[0.0; PANEL]; TILE_BODIES]; TILE_PANELS];
    }
    /// Adds columns `from..to` to the sums: NP panel loads and 8 broadcast coefficients feed NP × 8
    /// multiply-adds per column.
    ///
    /// # Safety
    /// AVX-512F is enabled where this is inlined; panel q's column k is `dp[q·stride + 16k ..][..16]` and body
    /// j's coefficient `ap[8k + j]` for every k in `from..to`; `acc` holds NP × 8 sums of 16 floats.
    #[inline(always)]
    unsafe fn columns<const NP: usize>(
        dp: *const f32,
        ap: *const f32,
        stride: usize,
        acc: *mut f32,
        from: usize,
        to: usize,
    ) {
        for k in from..to {
            // SAFETY: as the function's contract.
            unsafe {
                let mut v = [_mm512_setzero_ps(); NP];
                for (q, v) in v.iter_mut().enumerate() {
                    *v = _mm512_loadu_ps(dp.add(q * stride + k * PANEL));
                }
                for j in 0..TILE_BODIES {
                    let x = _mm512_set1_ps(*ap.add(k * TILE_BODIES + j));
                    for (q, v) in v.iter().enumerate() {
                        let s = acc.add((q * TILE_BODIES + j) * PANEL);
                        _mm512_storeu_ps(s, _mm512_fmadd_ps(*v, x, _mm512_loadu_ps(s)));
                    }
                }
            }
        }
    }

    /// The runs' parts inside the block of columns `ks`.
    fn clip<'a>(
        runs: &'a [std::ops::Range<usize>],
        ks: &'a std::ops::Range<usize>,
    ) -> impl Iterator<Item = (usize, usize)> + 'a {
        runs.iter()
            .map(|r| (r.start.max(ks.start), r.end.min(ks.end)))
            .filter(|(from, to)| from < to)
    }
    // SAFETY (both loops): the columns are below runs.end() ≤ kc, inside `d` and `a` (asserted above); the
    // sums are `partial`'s NP × 8 × 16 floats.
    let acc = partial.as_mut_ptr().cast::<f32>();
    for (from, to) in clip(&runs.head, &ks) {
        unsafe { columns::<NP>(dp, ap, stride, acc, from, to) };
    }
    // This block writes `first` if the split column ends in it (a split at 0 belongs to the first block).
    if (ks.start < split && split <= ks.end) || (split == 0 && ks.start == 0) {
        write::<NP>(partial, base, start, first);
    }
    let acc = partial.as_mut_ptr().cast::<f32>();
    for (from, to) in clip(&runs.tail, &ks) {
        unsafe { columns::<NP>(dp, ap, stride, acc, from, to) };
    }
    if ks.end == kc {
        write::<NP>(partial, base, start, all);
    }
}

/// Bodies per half of a group in [`tile_by_halves`].
const HALF: usize = TILE_BODIES / 2;

/// Sums of 16 rows (one panel) for [`HALF`] bodies: `[body][row]`.
type Quarter = [[f32; PANEL]; HALF];

/// The many-body tile for instruction sets with sixteen 256-bit or thirty-two 128-bit registers (AVX2, NEON),
/// where a whole group's sums (3 panels × 8 bodies × 16 rows) do not fit: each panel is taken with half the
/// group's bodies at a time, 16 rows × 4 bodies of sums in registers while `columns` adds the block's columns
/// (the panel's block, 8 KiB, stays in L1 for the second half). Same contract and results as [`tile_avx512`].
///
/// `columns(panel, a, sums, from, to)` adds, for every column `k` in `from..to`, `panel[16k + i] · a[8k + j]`
/// to `sums[j][i]` (`a` starts at the half's first body).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn tile_by_halves<const NP: usize>(
    d: &[f32],
    stride: usize,
    a: &[f32],
    ks: std::ops::Range<usize>,
    runs: &Runs,
    split: usize,
    kc: usize,
    partial: &mut Partial,
    base: &[f32],
    start: usize,
    first: &mut [&mut [MaybeUninit<f32>]],
    all: &mut [&mut [MaybeUninit<f32>]],
    columns: impl Fn(&[f32], &[f32], &mut Quarter, usize, usize),
) {
    assert!(
        NP <= TILE_PANELS
            && (NP - 1) * stride + kc * PANEL <= d.len()
            && a.len() >= kc * TILE_BODIES
            && ks.end <= kc
            && split <= kc
            && runs.end() <= kc
            && base.len() > PANEL * (NP - 1)
            && first.len() <= TILE_BODIES
            && first.len() == all.len()
    );
    if ks.start == 0 {
        *partial = [[[0.0; PANEL]; TILE_BODIES]; TILE_PANELS];
    }
    let sweep = |partial: &mut Partial, runs: &[std::ops::Range<usize>]| {
        for (q, sums) in partial.iter_mut().take(NP).enumerate() {
            let panel = &d[q * stride..q * stride + kc * PANEL];
            for (h, sums) in sums.chunks_exact_mut(HALF).enumerate() {
                let sums: &mut Quarter = sums.try_into().expect("half a group");
                for r in runs {
                    let (from, to) = (r.start.max(ks.start), r.end.min(ks.end));
                    if from < to {
                        columns(panel, &a[HALF * h..], sums, from, to);
                    }
                }
            }
        }
    };
    // `out[j][start + 16q + i] = base[16q + i] + sums[q][j][i]` for the rows `base` has.
    let write = |partial: &Partial, outs: &mut [&mut [MaybeUninit<f32>]]| {
        for (q, sums) in partial.iter().take(NP).enumerate() {
            let rows = PANEL * q..(PANEL * (q + 1)).min(base.len());
            for (sums, out) in sums.iter().zip(outs.iter_mut()) {
                let out = &mut out[start + rows.start..start + rows.end];
                for ((o, &b), &s) in out.iter_mut().zip(&base[rows.clone()]).zip(sums) {
                    o.write(b + s);
                }
            }
        }
    };
    sweep(partial, &runs.head);
    // This block writes `first` if the split column ends in it (a split at 0 belongs to the first block).
    if (ks.start < split && split <= ks.end) || (split == 0 && ks.start == 0) {
        write(partial, first);
    }
    sweep(partial, &runs.tail);
    if ks.end == kc {
        write(partial, all);
    }
}

/// [`tile_by_halves`] with AVX2/FMA: per column two 8-lane panel loads and four broadcast coefficients feed
/// eight multiply-adds into 8 accumulators (16 rows × 4 bodies).
///
/// # Safety
/// The CPU has AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
unsafe fn tile_avx2<const NP: usize>(
    d: &[f32],
    stride: usize,
    a: &[f32],
    ks: std::ops::Range<usize>,
    runs: &Runs,
    split: usize,
    kc: usize,
    partial: &mut Partial,
    base: &[f32],
    start: usize,
    first: &mut [&mut [MaybeUninit<f32>]],
    all: &mut [&mut [MaybeUninit<f32>]],
) {
    /// # Safety
    /// AVX2 and FMA are enabled where this is inlined.
    #[inline(always)]
    unsafe fn columns(panel: &[f32], a: &[f32], sums: &mut Quarter, from: usize, to: usize) {
        use std::arch::x86_64::*;
        assert!(from < to && to * PANEL <= panel.len() && to * TILE_BODIES - HALF <= a.len());
        let (p, c, s) = (panel.as_ptr(), a.as_ptr(), sums.as_mut_ptr().cast::<f32>());
        // SAFETY: panel column k is p[16k..16k + 16] and body j's coefficient c[8k + j] (j < 4) for k < to
        // (asserted); the sums are 4 × 16 floats.
        unsafe {
            let mut v = [_mm256_setzero_ps(); 2 * HALF];
            for (i, v) in v.iter_mut().enumerate() {
                *v = _mm256_loadu_ps(s.add(8 * i));
            }
            for k in from..to {
                let lo = _mm256_loadu_ps(p.add(k * PANEL));
                let hi = _mm256_loadu_ps(p.add(k * PANEL + 8));
                for j in 0..HALF {
                    let x = _mm256_broadcast_ss(&*c.add(k * TILE_BODIES + j));
                    v[2 * j] = _mm256_fmadd_ps(lo, x, v[2 * j]);
                    v[2 * j + 1] = _mm256_fmadd_ps(hi, x, v[2 * j + 1]);
                }
            }
            for (i, v) in v.iter().enumerate() {
                _mm256_storeu_ps(s.add(8 * i), *v);
            }
        }
    }
    tile_by_halves::<NP>(
        d,
        stride,
        a,
        ks,
        runs,
        split,
        kc,
        partial,
        base,
        start,
        first,
        all,
        // SAFETY: this function runs with AVX2 and FMA (its caller's promise).
        |panel, a, sums, from, to| unsafe { columns(panel, a, sums, from, to) },
    )
}

/// [`tile_by_halves`] with NEON: per column four 4-lane panel loads and one load of four coefficients feed
/// sixteen multiply-adds by lane into 16 accumulators (16 rows × 4 bodies).
///
/// # Safety
/// None beyond [`TileFn`]'s (NEON is always present on AArch64).
#[cfg(target_arch = "aarch64")]
#[allow(clippy::too_many_arguments)]
unsafe fn tile_neon<const NP: usize>(
    d: &[f32],
    stride: usize,
    a: &[f32],
    ks: std::ops::Range<usize>,
    runs: &Runs,
    split: usize,
    kc: usize,
    partial: &mut Partial,
    base: &[f32],
    start: usize,
    first: &mut [&mut [MaybeUninit<f32>]],
    all: &mut [&mut [MaybeUninit<f32>]],
) {
    #[inline(always)]
    fn columns(panel: &[f32], a: &[f32], sums: &mut Quarter, from: usize, to: usize) {
        use std::arch::aarch64::*;
        assert!(from < to && to * PANEL <= panel.len() && to * TILE_BODIES - HALF <= a.len());
        let (p, c, s) = (panel.as_ptr(), a.as_ptr(), sums.as_mut_ptr().cast::<f32>());
        // SAFETY: panel column k is p[16k..16k + 16] and the half's coefficients c[8k..8k + 4] for k < to
        // (asserted); the sums are 4 × 16 floats.
        unsafe {
            let mut v = [vdupq_n_f32(0.0); 4 * HALF];
            for (i, v) in v.iter_mut().enumerate() {
                *v = vld1q_f32(s.add(4 * i));
            }
            for k in from..to {
                let x = vld1q_f32(c.add(k * TILE_BODIES));
                for e in 0..4 {
                    let col = vld1q_f32(p.add(k * PANEL + 4 * e));
                    v[e] = vfmaq_laneq_f32::<0>(v[e], col, x);
                    v[4 + e] = vfmaq_laneq_f32::<1>(v[4 + e], col, x);
                    v[8 + e] = vfmaq_laneq_f32::<2>(v[8 + e], col, x);
                    v[12 + e] = vfmaq_laneq_f32::<3>(v[12 + e], col, x);
                }
            }
            for (i, v) in v.iter().enumerate() {
                vst1q_f32(s.add(4 * i), *v);
            }
        }
    }
    tile_by_halves::<NP>(
        d, stride, a, ks, runs, split, kc, partial, base, start, first, all, columns,
    )
}

/// Linear blend skinning in place: `x ← (Σ_j w_j A_j) · [x, 1]` over each vertex's joints in `weights`, every
/// `A_j` given as four columns of four f32 (rotation columns, then the offset; the fourth lanes unused).
pub(crate) fn skin(
    vertices: &mut [glam::Vec3],
    weights: &Chunked,
    mats: &[[f32; 16]],
    kernel: Kernel,
) {
    assert!(weights.rows() == vertices.len() && weights.cols <= mats.len());
    match kernel {
        Kernel::Plain => skin_plain(vertices, weights, mats),
        // SAFETY (all three): the kernel's CPU features were found when it was chosen; every column indexes
        // `mats` (asserted above).
        #[cfg(target_arch = "x86_64")]
        Kernel::Avx2 => unsafe { skin_avx2(vertices, weights, mats) },
        #[cfg(target_arch = "x86_64")]
        Kernel::Avx512 => unsafe { skin_avx512(vertices, weights, mats) },
        #[cfg(target_arch = "aarch64")]
        Kernel::Neon => unsafe { skin_neon(vertices, weights, mats) },
    }
}

fn skin_plain(vertices: &mut [glam::Vec3], weights: &Chunked, mats: &[[f32; 16]]) {
    use glam::Vec3A;
    for (v, x) in vertices.iter_mut().enumerate() {
        // Four 4-lane multiply-adds per joint (SSE), the blend applied once.
        let mut m = [Vec3A::ZERO; 4];
        let (joints, w) = weights.row(v);
        for (joints, w) in joints.iter().zip(w) {
            for (&j, &w) in joints.iter().zip(w) {
                for (m, col) in m.iter_mut().zip(mats[j as usize].chunks_exact(4)) {
                    *m += Vec3A::new(col[0], col[1], col[2]) * w;
                }
            }
        }
        *x = glam::Vec3::from(m[0] * x.x + m[1] * x.y + m[2] * x.z + m[3]);
    }
}

/// [`skin_plain`] with one 512-bit register holding a whole 3 × 4 blend: one multiply-add per joint, then
/// `[x x x x y y y y z z z z 1 1 1 1] ⊙ blend` summed over its four column lanes.
///
/// Vertices are read and written 16 bytes at a time, the fourth float being the next vertex's `x`: each vertex
/// is loaded before the store of the one before it overwrites that float (with the blend's unused lane), and
/// the last vertex, whose 16 bytes would pass the end, is read and written alone.
///
/// # Safety
/// The CPU has AVX-512F and every column of `weights` indexes `mats`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn skin_avx512(vertices: &mut [glam::Vec3], weights: &Chunked, mats: &[[f32; 16]]) {
    use std::arch::x86_64::*;

    /// Vertex `v`'s blend applied to `[x, y, z, 1]`: lanes 0–2 the skinned position, lane 3 zero.
    #[inline(always)]
    fn skinned(v: usize, x: __m128, weights: &Chunked, mats: &[[f32; 16]]) -> __m128 {
        // SAFETY: AVX-512F is enabled where this is inlined; joints index `mats` (the caller's promise), each
        // matrix 16 floats.
        unsafe {
            let mut m = _mm512_setzero_ps();
            let (joints, w) = weights.row(v);
            for (joints, w) in joints.iter().zip(w) {
                for i in 0..CHUNK {
                    m = _mm512_fmadd_ps(
                        _mm512_set1_ps(w[i]),
                        _mm512_loadu_ps(mats.get_unchecked(joints[i] as usize).as_ptr()),
                        m,
                    );
                }
            }
            let spread = _mm512_set_epi32(3, 3, 3, 3, 2, 2, 2, 2, 1, 1, 1, 1, 0, 0, 0, 0);
            let xyz1 = _mm_blend_ps::<0b1000>(x, _mm_set1_ps(1.0));
            let p = _mm512_mul_ps(
                m,
                _mm512_permutexvar_ps(spread, _mm512_castps128_ps512(xyz1)),
            );
            let half = _mm256_add_ps(
                _mm512_castps512_ps256(p),
                _mm256_castpd_ps(_mm512_extractf64x4_pd::<1>(_mm512_castps_pd(p))),
            );
            _mm_add_ps(
                _mm256_castps256_ps128(half),
                _mm256_extractf128_ps::<1>(half),
            )
        }
    }

    let n = vertices.len();
    let Some(last) = n.checked_sub(1) else {
        return;
    };
    let xs = vertices.as_mut_ptr().cast::<f32>();
    // SAFETY: vertex v is the floats 3v..3v + 3 < 3n; a 16-byte access at vertex v < last ends at 3v + 4 ≤ 3n.
    unsafe {
        let alone =
            |v: usize| _mm_set_ps(0.0, *xs.add(3 * v + 2), *xs.add(3 * v + 1), *xs.add(3 * v));
        let mut x = if last > 0 { _mm_loadu_ps(xs) } else { alone(0) };
        for v in 0..last {
            let next = if v + 1 < last {
                _mm_loadu_ps(xs.add(3 * (v + 1)))
            } else {
                alone(last)
            };
            _mm_storeu_ps(xs.add(3 * v), skinned(v, x, weights, mats));
            x = next;
        }
        let mut out = [0.0f32; 4];
        _mm_storeu_ps(out.as_mut_ptr(), skinned(last, x, weights, mats));
        std::ptr::copy_nonoverlapping(out.as_ptr(), xs.add(3 * last), 3);
    }
}

/// [`skin_plain`] with the 3 × 4 blend in two 256-bit registers (columns 0–1 and 2–3): two multiply-adds per
/// joint, then `[x x x x y y y y] ⊙ low + [z z z z 1 1 1 1] ⊙ high` summed over its halves.
///
/// # Safety
/// The CPU has AVX2 and FMA, and every column of `weights` indexes `mats`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn skin_avx2(vertices: &mut [glam::Vec3], weights: &Chunked, mats: &[[f32; 16]]) {
    use std::arch::x86_64::*;
    for (v, x) in vertices.iter_mut().enumerate() {
        let (joints, w) = weights.row(v);
        // SAFETY: joints index `mats` (the caller's promise), each matrix 16 floats.
        unsafe {
            let (mut low, mut high) = (_mm256_setzero_ps(), _mm256_setzero_ps());
            for (joints, w) in joints.iter().zip(w) {
                for i in 0..CHUNK {
                    let m = mats.get_unchecked(joints[i] as usize).as_ptr();
                    let w = _mm256_set1_ps(w[i]);
                    low = _mm256_fmadd_ps(w, _mm256_loadu_ps(m), low);
                    high = _mm256_fmadd_ps(w, _mm256_loadu_ps(m.add(8)), high);
                }
            }
            let xy = _mm256_setr_ps(x.x, x.x, x.x, x.x, x.y, x.y, x.y, x.y);
            let z1 = _mm256_setr_ps(x.z, x.z, x.z, x.z, 1.0, 1.0, 1.0, 1.0);
            let p = _mm256_fmadd_ps(low, xy, _mm256_mul_ps(high, z1));
            let r = _mm_add_ps(_mm256_castps256_ps128(p), _mm256_extractf128_ps::<1>(p));
            let mut out = [0.0f32; 4];
            _mm_storeu_ps(out.as_mut_ptr(), r);
            *x = glam::Vec3::new(out[0], out[1], out[2]);
        }
    }
}

/// [`skin_plain`] with NEON: the blend's four columns in four 128-bit registers, one multiply-add by scalar
/// each per joint.
///
/// # Safety
/// Every column of `weights` indexes `mats`.
#[cfg(target_arch = "aarch64")]
unsafe fn skin_neon(vertices: &mut [glam::Vec3], weights: &Chunked, mats: &[[f32; 16]]) {
    use std::arch::aarch64::*;
    for (v, x) in vertices.iter_mut().enumerate() {
        let (joints, w) = weights.row(v);
        // SAFETY: joints index `mats` (the caller's promise), each matrix 16 floats.
        unsafe {
            let mut m = [vdupq_n_f32(0.0); 4];
            for (joints, w) in joints.iter().zip(w) {
                for i in 0..CHUNK {
                    let a = mats.get_unchecked(joints[i] as usize).as_ptr();
                    for (c, m) in m.iter_mut().enumerate() {
                        *m = vfmaq_n_f32(*m, vld1q_f32(a.add(4 * c)), w[i]);
                    }
                }
            }
            let p = vfmaq_n_f32(
                vfmaq_n_f32(vfmaq_n_f32(m[3], m[0], x.x), m[1], x.y),
                m[2],
                x.z,
            );
            let mut out = [0.0f32; 4];
            vst1q_f32(out.as_mut_ptr(), p);
            *x = glam::Vec3::new(out[0], out[1], out[2]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparse::Csr;

    /// Every kernel this CPU runs.
    fn kernels() -> Vec<Kernel> {
        Simd::available()
            .into_iter()
            .filter_map(Simd::kernel)
            .collect()
    }

    #[test]
    fn simd_names_round_trip_and_auto_is_the_widest() {
        for simd in [
            Simd::Auto,
            Simd::Plain,
            Simd::Avx2,
            Simd::Avx512,
            Simd::Neon,
        ] {
            assert_eq!(simd.name().to_uppercase().parse::<Simd>().unwrap(), simd);
        }
        assert!("sse9".parse::<Simd>().is_err());
        let available = Simd::available();
        assert_eq!(available[0], Simd::Plain);
        assert_eq!(
            Simd::Auto.kernel().map(Kernel::simd),
            available.last().copied()
        );
    }

    #[test]
    fn skinning_kernels_agree_with_the_matrices() {
        // Four vertices on six joints, alternately a rotation about z with an offset and a scaling; the last
        // vertex has six weights (two chunks, the second padded).
        let a = [
            0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 0.0,
        ];
        let b = [
            2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 1.0, 0.0,
        ];
        #[rustfmt::skip]
        let dense = [
            1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 1.0, 0.0, 0.0, 0.0, 0.0,
            0.25, 0.75, 0.0, 0.0, 0.0, 0.0,
            0.1, 0.2, 0.1, 0.2, 0.3, 0.1,
        ];
        let x = glam::Vec3::new(1.0, 2.0, 3.0);
        let (ax, bx) = (
            glam::Vec3::new(-1.5, 1.0, 3.0),
            glam::Vec3::new(2.0, 4.0, 7.0),
        );
        let want = [ax, bx, ax * 0.25 + bx * 0.75, ax * 0.5 + bx * 0.5];
        let mats = [a, b, a, b, a, b];
        // Every length from one vertex (read and written alone) to four (16-byte accesses but the last).
        for n in 1..=4 {
            let weights = Chunked::new(&Csr::from_dense(&dense[..6 * n], n, 6));
            for kernel in kernels() {
                let mut got = vec![x; n];
                skin(&mut got, &weights, &mats, kernel);
                for (g, w) in got.iter().zip(&want) {
                    assert!(
                        (*g - *w).length() < 1e-6,
                        "{kernel:?}, {n} vertices: {g} {w}"
                    );
                }
            }
        }
    }

    /// Every kernel against the plain sum, for a matrix of a 4-column and a `wide`-column block side by side,
    /// `ldc`/`split`/`kc` as [`Panels::blend`], once as given and once with `zeros` columns left at zero by every
    /// body (skipped runs) and column 5 by body 0 alone (summed).
    fn check_kernels(
        rows: usize,
        wide: usize,
        split: usize,
        kc: usize,
        zeros: &[usize],
        bodies: &[usize],
    ) {
        let block = |cols: usize, seed: usize| -> Vec<f32> {
            (0..rows * cols)
                .map(|i| ((i * 7919 + seed) % 13) as f32 - 6.0)
                .collect()
        };
        let (left, right) = (block(4, 0), block(wide, 5));
        let m = Panels::side_by_side(rows, &[(&left, 4), (&right, wide)], Kernel::Plain);
        let entry = |r: usize, k: usize| {
            if k < 4 {
                left[r * 4 + k]
            } else {
                right[r * wide + k - 4]
            }
        };
        assert_eq!(m.get(rows - 1, 7), entry(rows - 1, 7));
        let ldc = wide;
        let base: Vec<f32> = (0..rows).map(|r| r as f32 * 0.5).collect();
        for (bodies, with_zeros) in bodies.iter().flat_map(|&b| [(b, false), (b, true)]) {
            let mut coeffs: Vec<f32> = (0..bodies * ldc + 1)
                .map(|i| (i as f32 * 0.37).sin())
                .collect();
            if with_zeros {
                for b in 0..bodies {
                    for &k in zeros {
                        coeffs[1 + ldc * b + k] = 0.0;
                    }
                }
                coeffs[1 + 5] = 0.0;
            }
            // The sum and a bound on its rounding error.
            let sum = |b: usize, r: usize, upto: usize| {
                let terms = (0..upto).map(|k| entry(r, k) * coeffs[1 + ldc * b + k]);
                let size = base[r].abs() + terms.clone().map(f32::abs).sum::<f32>();
                (base[r] + terms.sum::<f32>(), 1e-5 * size + 1e-4)
            };
            for kernel in kernels() {
                let m = Panels {
                    kernel,
                    ..m.clone()
                };
                let (mut first, mut all) = (
                    vec![vec![MaybeUninit::<f32>::uninit(); rows]; bodies],
                    vec![vec![MaybeUninit::<f32>::uninit(); rows]; bodies],
                );
                m.blend(
                    &base,
                    &coeffs[1..],
                    ldc,
                    split,
                    kc,
                    &mut first.iter_mut().map(|v| &mut v[..]).collect::<Vec<_>>(),
                    &mut all.iter_mut().map(|v| &mut v[..]).collect::<Vec<_>>(),
                );
                // SAFETY: blend initialises every row of every output.
                let [first, all] = [first, all].map(|v| {
                    v.into_iter()
                        .map(|v| v.into_iter().map(|x| unsafe { x.assume_init() }).collect())
                        .collect::<Vec<Vec<f32>>>()
                });
                for b in 0..bodies {
                    for r in 0..rows {
                        for (got, (want, tol)) in
                            [(first[b][r], sum(b, r, split)), (all[b][r], sum(b, r, kc))]
                        {
                            assert!(
                                (got - want).abs() <= tol,
                                "{kernel:?}, {bodies} bodies, zeros {with_zeros}, body {b} row {r}: {got} vs {want}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn every_kernel_matches_the_plain_sum() {
        // 4 + 15 columns (the first 6 summed apart, 13 used) exercise the 4-column remainder; 37 rows the padded
        // last panel and one 3-panel tile; 1100 rows several parallel tasks of both kernels and 1- and 2-panel
        // tiles; 1/3/8/17 bodies one, a partial, a full and an odd group. Zero runs on both sides of the split,
        // at the very start and at the end.
        for rows in [37, 1100] {
            check_kernels(rows, 15, 6, 13, &[0, 2, 3, 7, 8, 12], &[1, 3, 8, 17]);
        }
        // 4 + 300 columns: three column blocks of the many-body kernel, the split inside the second, zero runs
        // across both block boundaries and the split.
        let zeros: Vec<usize> = (0..3)
            .chain(120..140)
            .chain(250..260)
            .chain([299])
            .collect();
        check_kernels(37, 300, 130, 300, &zeros, &[1, 9]);
    }
}
