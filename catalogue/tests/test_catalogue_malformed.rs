//! Malformed catalogue CSVs are errors that name the source, the line, the column and the
//! offending value — never a silently wrong catalogue.
//!
//! Tolerance: none — exact error fields. Reference values: the small CSV texts written in this
//! test (line numbers are 1-based, the header is line 1).
use rockfrag_catalogue::{Catalogue, CatalogueError};

const HEADER: &str = "rsn,earthquake,year,station,magnitude,rrup_km,rhypo_km,tp_s,pgv_cm_s,orientation_wrt_north_deg,orientation_wrt_fault_parallel_deg,fault_normal_pulse,directivity_effect,in_thesis_set";
const ROW_77: &str = "77,San Fernando,1971,Pacoima Dam (upper left abut),6.6,1.8,17.6,1.64,121.9,189,84,1,1,yes";
const ROW_143: &str = "143,\"Tabas, Iran\",1978,Tabas,7.3,2.0,55.5,6.19,129.7,0,30,0,1,yes";

fn csv(rows: &[&str]) -> String {
    let mut s = String::from(HEADER);
    for r in rows {
        s.push('\n');
        s.push_str(r);
    }
    s.push('\n');
    s
}

/// `(source, line, column, value)` of a `Csv` error.
fn csv_error(text: &str) -> (String, usize, String, String, String) {
    match Catalogue::parse("my_catalogue.csv", text).unwrap_err() {
        CatalogueError::Csv { source_name, line, column, value, reason } => (source_name, line, column, value, reason),
        other => panic!("expected Csv error, got {other:?}"),
    }
}

#[test]
fn valid_small_catalogue_parses() {
    // Tolerance: exact. Reference: the two rows above (a quoted name with a comma, CRLF endings,
    // a blank line and columns in another order must all be accepted).
    let cat = Catalogue::parse("ok.csv", &csv(&[ROW_77, "", ROW_143]).replace('\n', "\r\n")).unwrap();
    assert_eq!(cat.len(), 2);
    assert_eq!(cat.get(143).unwrap().earthquake, "Tabas, Iran");
    // reordered columns + an extra column + a UTF-8 byte-order mark (spreadsheet export)
    let reordered = "\u{feff}in_thesis_set,extra,rsn,earthquake,year,station,magnitude,rrup_km,rhypo_km,tp_s,pgv_cm_s,orientation_wrt_north_deg,orientation_wrt_fault_parallel_deg,fault_normal_pulse,directivity_effect\n\
                     no,zzz,20,Northern Calif-03,1954,Ferndale City Hall,6.5,27.0,32.4,2.00,40.3,-999,47,-999,0\n";
    let cat = Catalogue::parse("reordered.csv", reordered).unwrap();
    let e = cat.get(20).unwrap();
    assert_eq!((e.in_thesis_set, e.orientation_wrt_north_deg, e.fault_normal_pulse, e.directivity_effect), (false, None, None, Some(false)));
    assert_eq!(e.orientation_wrt_fault_parallel_deg, Some(47.0));
}

#[test]
fn missing_column_names_source_and_column() {
    // Tolerance: exact. Reference: HEADER without `tp_s`.
    let header = HEADER.replace(",tp_s", "");
    match Catalogue::parse("my_catalogue.csv", &format!("{header}\n")).unwrap_err() {
        e @ CatalogueError::MissingColumn { .. } => {
            let msg = e.to_string();
            let CatalogueError::MissingColumn { source_name, column, header: found } = e else { unreachable!() };
            assert_eq!(source_name, "my_catalogue.csv");
            assert_eq!(column, "tp_s");
            assert_eq!(found, header);
            assert!(msg.contains("my_catalogue.csv") && msg.contains("line 1") && msg.contains("tp_s"), "{msg}");
        }
        other => panic!("expected MissingColumn, got {other:?}"),
    }
    // an empty file lacks the first column
    assert!(matches!(
        Catalogue::parse("empty.csv", "").unwrap_err(),
        CatalogueError::MissingColumn { column, .. } if column == "rsn"
    ));
}

#[test]
fn bad_number_names_line_column_and_value() {
    // Tolerance: exact. Reference: row 3 (line 3) has magnitude `6.5x`.
    let bad = ROW_143.replace("7.3", "6.5x");
    let (source, line, column, value, _) = csv_error(&csv(&[ROW_77, &bad]));
    assert_eq!((source.as_str(), line, column.as_str(), value.as_str()), ("my_catalogue.csv", 3, "magnitude", "6.5x"));
    // non-finite numbers are refused too
    let (_, line, column, value, _) = csv_error(&csv(&[&ROW_77.replace("121.9", "NaN")]));
    assert_eq!((line, column.as_str(), value.as_str()), (2, "pgv_cm_s", "NaN"));
    let (_, _, column, value, _) = csv_error(&csv(&[&ROW_77.replace("1.64", "inf")]));
    assert_eq!((column.as_str(), value.as_str()), ("tp_s", "inf"));
    // a bad RSN and a bad year
    let (_, line, column, value, _) = csv_error(&csv(&[ROW_77, &ROW_143.replace("143,", "RSN143,")]));
    assert_eq!((line, column.as_str(), value.as_str()), (3, "rsn", "RSN143"));
    let (_, _, column, value, _) = csv_error(&csv(&[&ROW_77.replace("1971", "71a")]));
    assert_eq!((column.as_str(), value.as_str()), ("year", "71a"));
}

#[test]
fn bad_flag_names_line_column_and_value() {
    // Tolerance: exact. Reference: `directivity_effect` = `yes` (flags are 1/0/−999) and
    // `in_thesis_set` = `1` (it is yes/no).
    let bad = ROW_77.replace(",1,1,yes", ",1,yes,yes");
    let (source, line, column, value, reason) = csv_error(&csv(&[&bad]));
    assert_eq!((source.as_str(), line, column.as_str(), value.as_str()), ("my_catalogue.csv", 2, "directivity_effect", "yes"));
    assert!(reason.contains("1, 0 or -999"), "{reason}");
    let bad = ROW_77.replace(",1,1,yes", ",1,1,1");
    let (_, line, column, value, _) = csv_error(&csv(&[ROW_143, "", &bad]));
    assert_eq!((line, column.as_str(), value.as_str()), (4, "in_thesis_set", "1"));
}

#[test]
fn short_row_names_the_missing_column() {
    // Tolerance: exact. Reference: row 2 truncated after `tp_s` (9 of 14 fields).
    let short: String = ROW_77.split(',').take(8).collect::<Vec<_>>().join(",");
    let (_, line, column, value, reason) = csv_error(&csv(&[&short]));
    assert_eq!((line, column.as_str(), value.as_str()), (2, "pgv_cm_s", ""));
    assert!(reason.contains("missing field"), "{reason}");
}

#[test]
fn duplicate_rsn_names_both_lines() {
    // Tolerance: exact. Reference: RSN 77 on lines 2 and 4.
    let err = Catalogue::parse("my_catalogue.csv", &csv(&[ROW_77, ROW_143, ROW_77])).unwrap_err();
    let msg = err.to_string();
    match err {
        CatalogueError::DuplicateRsn { source_name, line, first_line, rsn } => {
            assert_eq!((source_name.as_str(), line, first_line, rsn), ("my_catalogue.csv", 4, 2, 77));
        }
        other => panic!("expected DuplicateRsn, got {other:?}"),
    }
    assert!(msg.contains("my_catalogue.csv") && msg.contains("line 4") && msg.contains("rsn") && msg.contains("77"), "{msg}");
}

#[test]
fn error_messages_carry_everything() {
    // Tolerance: substring checks. Reference: the Display format of CatalogueError::Csv.
    let err = Catalogue::parse("cat.csv", &csv(&[&ROW_77.replace("6.6", "six")])).unwrap_err();
    let msg = err.to_string();
    for part in ["cat.csv", "line 2", "magnitude", "six"] {
        assert!(msg.contains(part), "`{part}` missing from: {msg}");
    }
}
