//! Compressed sparse rows: the real `J_regressor` and `weights` are more than 95 % zeros.

/// A sparse matrix in CSR form with `f32` values.
#[derive(Clone, Debug, PartialEq)]
pub struct Csr {
    /// Number of columns.
    pub cols: usize,
    /// Row `r` holds entries `offsets[r]..offsets[r + 1]`.
    pub offsets: Vec<u32>,
    /// Column of each entry.
    pub indices: Vec<u32>,
    /// Value of each entry.
    pub values: Vec<f32>,
}

impl Csr {
    /// The non-zero entries of a dense row-major `rows × cols` matrix.
    pub fn from_dense(dense: &[f32], rows: usize, cols: usize) -> Self {
        debug_assert_eq!(dense.len(), rows * cols);
        let mut offsets = Vec::with_capacity(rows + 1);
        let (mut indices, mut values) = (Vec::new(), Vec::new());
        offsets.push(0);
        for row in dense.chunks_exact(cols.max(1)).take(rows) {
            for (c, &v) in row.iter().enumerate() {
                if v != 0.0 {
                    indices.push(c as u32);
                    values.push(v);
                }
            }
            offsets.push(indices.len() as u32);
        }
        Self {
            cols,
            offsets,
            indices,
            values,
        }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The `(column, value)` entries of row `r`.
    pub fn row(&self, r: usize) -> impl Iterator<Item = (usize, f32)> + '_ {
        let (a, b) = (self.offsets[r] as usize, self.offsets[r + 1] as usize);
        self.indices[a..b]
            .iter()
            .zip(&self.values[a..b])
            .map(|(&c, &v)| (c as usize, v))
    }

    /// Row-major dense copy.
    pub fn to_dense(&self) -> Vec<f32> {
        let mut out = vec![0.0; self.rows() * self.cols];
        for r in 0..self.rows() {
            for (c, v) in self.row(r) {
                out[r * self.cols + c] = v;
            }
        }
        out
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.values.len()
    }
}

/// Entries per chunk of [`Chunked`].
pub(crate) const CHUNK: usize = 4;

/// The rows of a [`Csr`] in zero-padded chunks of [`CHUNK`] entries, for loops that run a fixed number of
/// multiply-adds per chunk instead of branching on each row's length (skinning: most vertices have at most
/// four joints, so one chunk each, and the loop no longer mispredicts at every vertex).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Chunked {
    /// Number of columns: every stored column is below it.
    pub(crate) cols: usize,
    /// Row `r` holds chunks `offsets[r]..offsets[r + 1]`.
    offsets: Vec<u32>,
    /// Columns of each chunk (padding repeats the row's first column, with value 0).
    columns: Vec<[u32; CHUNK]>,
    /// Values of each chunk.
    values: Vec<[f32; CHUNK]>,
}

impl Chunked {
    /// The same entries, in the same order, chunked.
    pub(crate) fn new(m: &Csr) -> Self {
        let mut offsets = Vec::with_capacity(m.rows() + 1);
        let (mut columns, mut values) = (Vec::new(), Vec::new());
        offsets.push(0);
        for r in 0..m.rows() {
            let entries: Vec<(usize, f32)> = m.row(r).collect();
            for chunk in entries.chunks(CHUNK) {
                let mut c = [chunk[0].0 as u32; CHUNK];
                let mut v = [0.0; CHUNK];
                for (i, &(col, val)) in chunk.iter().enumerate() {
                    (c[i], v[i]) = (col as u32, val);
                }
                columns.push(c);
                values.push(v);
            }
            offsets.push(columns.len() as u32);
        }
        Self {
            cols: (m.indices.iter().map(|&c| c as usize + 1).max())
                .unwrap_or(0)
                .max(m.cols),
            offsets,
            columns,
            values,
        }
    }

    /// Number of rows.
    pub(crate) fn rows(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The chunks of row `r`: their columns and their values.
    #[inline]
    pub(crate) fn row(&self, r: usize) -> (&[[u32; CHUNK]], &[[f32; CHUNK]]) {
        let range = self.offsets[r] as usize..self.offsets[r + 1] as usize;
        (&self.columns[range.clone()], &self.values[range])
    }

    /// Bytes of the arrays.
    pub(crate) fn memory_bytes(&self) -> usize {
        self.offsets.len() * 4 + self.columns.len() * 8 * CHUNK
    }
}
