//! The npz reader on files numpy wrote (scripts/reference/npz_fixture.py) and on hostile archives.

use std::io::Write;

use manikin_io::npz::{Data, Npz};
use manikin_io::Error;

#[test]
fn reads_what_numpy_wrote() {
    let npz = Npz::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/quirks.npz"
    ))
    .unwrap();
    // The pickled dict is listed, not read, and not an error.
    assert_eq!(npz.skipped.len(), 1);
    assert_eq!(npz.skipped[0].name, "joint2num");
    assert!(npz.skipped[0].reason.contains("pickled"));
    let v = npz.get("v_template").unwrap();
    assert_eq!(v.shape, vec![2, 3]);
    assert_eq!(v.data, Data::F32(vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0]));
    assert_eq!(npz.get("f").unwrap().data, Data::U32(vec![0, 1, 2]));
    // kintree_table[0][0] of real files holds 2^32 − 1 as int64: kept as is.
    assert_eq!(
        npz.get("kintree_table").unwrap().to_i64().unwrap(),
        vec![4294967295, 0, 0, 1]
    );
    // A Fortran-ordered array comes back in C order.
    let f = npz.get("fortran").unwrap();
    assert_eq!(f.shape, vec![2, 3, 4]);
    assert_eq!(f.to_f64(), (0..24).map(f64::from).collect::<Vec<_>>());
    assert_eq!(npz.get("flag").unwrap().data, Data::Bool(vec![true, false]));
    let c = Npz::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/compressed.npz"
    ))
    .unwrap();
    let big = c.get("big").unwrap();
    assert_eq!(big.shape, vec![10, 100]);
    assert!((big.to_f64()[999] - 1.0).abs() < 1e-15);
}

/// An archive holding one `.npy` member with the given header and payload.
fn archive(header: &str, payload: &[u8]) -> Vec<u8> {
    let mut npy = b"\x93NUMPY\x01\x00".to_vec();
    let mut h = header.to_string();
    while !(10 + h.len() + 1).is_multiple_of(64) {
        h.push(' ');
    }
    h.push('\n');
    npy.extend_from_slice(&(h.len() as u16).to_le_bytes());
    npy.extend_from_slice(h.as_bytes());
    npy.extend_from_slice(payload);
    let mut cursor = std::io::Cursor::new(Vec::new());
    {
        let mut zip = npyz::zip::ZipWriter::new(&mut cursor);
        zip.start_file("x.npy", npyz::zip::write::FileOptions::default())
            .unwrap();
        zip.write_all(&npy).unwrap();
        zip.finish().unwrap();
    }
    cursor.into_inner()
}

#[test]
fn hostile_headers_are_refused_before_allocating() {
    let huge = archive(
        "{'descr': '<f8', 'fortran_order': False, 'shape': (1000000000000, 1000), }",
        &[0; 64],
    );
    assert!(matches!(
        Npz::from_bytes(&huge),
        Err(Error::TooLarge { .. })
    ));
    let short = archive(
        "{'descr': '<f4', 'fortran_order': False, 'shape': (100,), }",
        &[0; 16],
    );
    assert!(matches!(
        Npz::from_bytes(&short),
        Err(Error::TooLarge { .. })
    ));
    let bad_header = archive("{'descr': '<f8', 'shape': ", &[]);
    assert!(Npz::from_bytes(&bad_header).is_err());
    let ok = archive(
        "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }",
        &1.5f64.to_le_bytes().repeat(2),
    );
    assert_eq!(
        Npz::from_bytes(&ok).unwrap().get("x").unwrap().to_f64(),
        vec![1.5, 1.5]
    );
}
