//! `discover` on user folders: exactly the PEER files (`.AT2/.VT2/.DT2`, optionally `.gz`, any
//! case), sorted, with record ids and RSNs; duplicate ids are an error naming both files; a
//! single file path works; a missing path is an Io error naming it.
//!
//! Tolerance: none — exact lists. Reference values: the file names created by each test in a
//! temporary directory (discovery reads names only, so the contents are placeholders).
use rockfrag_catalogue::{classify_file_name, discover, rsn_from_file_name, CatalogueError};
use rockfrag_records::Quantity;
use std::path::{Path, PathBuf};

fn touch(dir: &Path, name: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, b"placeholder").unwrap();
    p
}

#[test]
fn mixed_folder_yields_exactly_the_peer_files_sorted() {
    // Tolerance: exact. Reference: the 5 PEER names created below, sorted by (record id, quantity).
    let dir = tempfile::tempdir().unwrap();
    for name in [
        "RSN1063_NORTHR_RRS228.AT2",
        "RSN1063_NORTHR_RRS228.VT2",
        "NST-N.at2.gz",
        "RSN615_WHITTIER.A_A-DWN180.AT2.GZ",
        "TCU076-V.DT2",
        "README.txt",
        "notes.AT2.bak",
        "RSN9.AT3",
        ".AT2",
        "download.zip",
    ] {
        touch(dir.path(), name);
    }
    std::fs::create_dir(dir.path().join("nested.AT2")).unwrap(); // a directory, even with a PEER-like name
    touch(&dir.path().join("nested.AT2"), "RSN1.AT2"); // not recursive
    let found = discover(&[dir.path().to_path_buf()]).unwrap();
    let got: Vec<(&str, Quantity, Option<u32>, &str)> =
        found.iter().map(|f| (f.record_id.as_str(), f.quantity, f.rsn_from_name, f.file_name.as_str())).collect();
    assert_eq!(
        got,
        [
            ("NST-N", Quantity::Acceleration, None, "NST-N.at2.gz"),
            ("RSN1063_NORTHR_RRS228", Quantity::Acceleration, Some(1063), "RSN1063_NORTHR_RRS228.AT2"),
            ("RSN1063_NORTHR_RRS228", Quantity::Velocity, Some(1063), "RSN1063_NORTHR_RRS228.VT2"),
            ("RSN615_WHITTIER.A_A-DWN180", Quantity::Acceleration, Some(615), "RSN615_WHITTIER.A_A-DWN180.AT2.GZ"),
            ("TCU076-V", Quantity::Displacement, None, "TCU076-V.DT2"),
        ]
    );
    for f in &found {
        assert_eq!(f.path, dir.path().join(&f.file_name));
    }
}

#[test]
fn same_record_plain_and_gzip_is_a_duplicate_naming_both() {
    // Tolerance: exact. Reference: `X.AT2` and `X.AT2.gz` created below (names sort `X.AT2` first).
    let dir = tempfile::tempdir().unwrap();
    let plain = touch(dir.path(), "RSN1106_KOBE_KJM000.AT2");
    let gz = touch(dir.path(), "RSN1106_KOBE_KJM000.AT2.gz");
    let err = discover(&[dir.path().to_path_buf()]).unwrap_err();
    let msg = err.to_string();
    match err {
        CatalogueError::DuplicateRecordId { record_id, first, second } => {
            assert_eq!(record_id, "RSN1106_KOBE_KJM000");
            assert_eq!((first, second), (plain.clone(), gz.clone()));
        }
        other => panic!("expected DuplicateRecordId, got {other:?}"),
    }
    assert!(msg.contains(&*plain.to_string_lossy()) && msg.contains(&*gz.to_string_lossy()), "{msg}");
}

#[test]
fn same_name_in_two_folders_is_a_duplicate_but_one_folder_twice_is_not() {
    // Tolerance: exact. Reference: `a/X.AT2` and `b/X.AT2` created below.
    let root = tempfile::tempdir().unwrap();
    let (a, b) = (root.path().join("a"), root.path().join("b"));
    std::fs::create_dir_all(&a).unwrap();
    std::fs::create_dir_all(&b).unwrap();
    let xa = touch(&a, "X.AT2");
    let xb = touch(&b, "X.AT2");
    match discover(&[a.clone(), b.clone()]).unwrap_err() {
        CatalogueError::DuplicateRecordId { record_id, first, second } => {
            assert_eq!((record_id.as_str(), first, second), ("X", xa.clone(), xb));
        }
        other => panic!("expected DuplicateRecordId, got {other:?}"),
    }
    // the same folder (or the same file) given twice is one file, not two processings
    let found = discover(&[a.clone(), a.clone(), xa.clone()]).unwrap();
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].path, xa);
}

#[test]
fn a_single_file_path_works() {
    // Tolerance: exact. Reference: the file created below; a file given explicitly is taken even
    // without a PEER extension (as acceleration, id = name without its last extension).
    let dir = tempfile::tempdir().unwrap();
    let file = touch(dir.path(), "RSN1063_NORTHR_RRS228.AT2.gz");
    let found = discover(std::slice::from_ref(&file)).unwrap();
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].record_id, "RSN1063_NORTHR_RRS228");
    assert_eq!(found[0].quantity, Quantity::Acceleration);
    assert_eq!(found[0].rsn_from_name, Some(1063));
    assert_eq!(found[0].path, file);

    let other = touch(dir.path(), "RSN615_WHITTIER.A_A-DWN180.txt");
    let found = discover(std::slice::from_ref(&other)).unwrap();
    assert_eq!((found[0].record_id.as_str(), found[0].quantity), ("RSN615_WHITTIER.A_A-DWN180", Quantity::Acceleration));
    let bare = touch(dir.path(), "record");
    assert_eq!(discover(&[bare]).unwrap()[0].record_id, "record");
}

#[test]
fn a_missing_path_is_an_io_error_naming_it() {
    // Tolerance: exact. Reference: a path that does not exist in the temporary directory.
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("no_such_download");
    let err = discover(std::slice::from_ref(&missing)).unwrap_err();
    let msg = err.to_string();
    match err {
        CatalogueError::Io { path, source } => {
            assert_eq!(path, missing);
            assert_eq!(source.kind(), std::io::ErrorKind::NotFound);
        }
        other => panic!("expected Io, got {other:?}"),
    }
    assert!(msg.contains("no_such_download"), "{msg}");
    // an empty folder is no error, just nothing
    assert!(discover(&[dir.path().to_path_buf()]).unwrap().is_empty());
}

#[test]
fn file_name_helpers() {
    // Tolerance: exact. Reference: PEER naming (NGA-West2 `RSN<n>_...`, older `STA-C.AT2`).
    assert_eq!(classify_file_name("RSN1063_NORTHR_RRS228.AT2"), Some((Quantity::Acceleration, "RSN1063_NORTHR_RRS228".into())));
    assert_eq!(classify_file_name("x.vt2.Gz"), Some((Quantity::Velocity, "x".into())));
    assert_eq!(classify_file_name("a.b.DT2"), Some((Quantity::Displacement, "a.b".into())));
    for not_peer in ["README.txt", "x.AT2.bak", ".AT2", "AT2", "x.gz", "", "x.AT2.gz.gz"] {
        assert_eq!(classify_file_name(not_peer), None, "{not_peer}");
    }
    assert_eq!(rsn_from_file_name("RSN1063_NORTHR_RRS228.AT2"), Some(1063));
    assert_eq!(rsn_from_file_name("rsn6928_DARFIELD_LPCCN80E.AT2"), Some(6928));
    assert_eq!(rsn_from_file_name("RSN0_X.AT2"), Some(0));
    for none in ["NST-N.AT2", "RSN_X.AT2", "XRSN12.AT2", "RSN99999999999999.AT2"] {
        assert_eq!(rsn_from_file_name(none), None, "{none}");
    }
}
