//! The one CSV reader of the committed references (and of the files the
//! scripts regenerate): a header and text records, with numeric access that
//! names the file and the column in its errors. The typed rows of each
//! reference are built from it in `verify/*/load.rs`.

use crate::error::CliError;
use std::collections::HashMap;
use std::path::Path;

/// A CSV as its header and its records (text fields).
#[derive(Debug, Clone, Default)]
pub struct CsvTable {
    /// The file's name, in error messages.
    pub source: String,
    pub headers: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl CsvTable {
    /// Index of column `name`.
    pub fn column(&self, name: &str) -> Result<usize, CliError> {
        self.headers
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| CliError::new(format!("CSV has no column '{name}'")))
    }
}

/// Read a CSV file (lines starting with `#` are comments).
pub fn read_csv(path: &Path) -> Result<CsvTable, CliError> {
    let err = |e: csv::Error| CliError::new(format!("{}: {e}", path.display()));
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(path)
        .map_err(err)?;
    let headers = reader
        .headers()
        .map_err(err)?
        .iter()
        .map(String::from)
        .collect();
    let mut rows = Vec::new();
    for r in reader.records() {
        rows.push(r.map_err(err)?.iter().map(String::from).collect());
    }
    Ok(CsvTable {
        source: path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default(),
        headers,
        rows,
    })
}

/// A numeric field of a CSV, with the file and column in the error.
pub fn parse_f64(text: &str, what: &str) -> Result<f64, CliError> {
    text.trim()
        .parse()
        .map_err(|_| CliError::new(format!("{what}: '{text}' is not a number")))
}

/// One record as column name -> text (for callers that look fields up by
/// name, such as the cross-crate tests).
pub type Row = HashMap<String, String>;

impl CsvTable {
    /// The text of column `col` in `row`.
    pub fn text<'a>(&self, row: &'a [String], col: &str) -> Result<&'a str, CliError> {
        let k = self
            .column(col)
            .map_err(|e| CliError::new(format!("{}: {e}", self.source)))?;
        Ok(&row[k])
    }

    /// The number in column `col` of `row`.
    pub fn num(&self, row: &[String], col: &str) -> Result<f64, CliError> {
        parse_f64(
            self.text(row, col)?,
            &format!("{} column {col}", self.source),
        )
    }

    /// The number in column `col` of `row`; `None` if the field is empty.
    pub fn opt_num(&self, row: &[String], col: &str) -> Result<Option<f64>, CliError> {
        let s = self.text(row, col)?;
        if s.trim().is_empty() {
            Ok(None)
        } else {
            parse_f64(s, &format!("{} column {col}", self.source)).map(Some)
        }
    }

    /// The records as name -> text maps.
    pub fn to_rows(&self) -> Vec<Row> {
        self.rows
            .iter()
            .map(|r| {
                self.headers
                    .iter()
                    .cloned()
                    .zip(r.iter().cloned())
                    .collect()
            })
            .collect()
    }
}

/// The number in field `key` of `row`; `None` if the field is empty.
pub fn row_num(row: &Row, key: &str) -> Result<Option<f64>, CliError> {
    let text = row
        .get(key)
        .ok_or_else(|| CliError::new(format!("CSV has no column '{key}'")))?;
    if text.trim().is_empty() {
        Ok(None)
    } else {
        parse_f64(text, &format!("column {key}")).map(Some)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> CsvTable {
        CsvTable {
            source: "t.csv".into(),
            headers: vec!["a".into(), "b".into()],
            rows: vec![vec!["1.5".into(), "".into()], vec!["x".into(), "2".into()]],
        }
    }

    #[test]
    fn fields_are_read_by_column_name_with_the_file_in_errors() {
        let t = table();
        assert_eq!(t.num(&t.rows[0], "a").unwrap(), 1.5);
        assert_eq!(t.opt_num(&t.rows[0], "b").unwrap(), None);
        assert_eq!(t.opt_num(&t.rows[1], "b").unwrap(), Some(2.0));
        let e = t.num(&t.rows[1], "a").unwrap_err().to_string();
        assert!(e.contains("t.csv column a") && e.contains("'x'"), "{e}");
        let e = t.num(&t.rows[0], "c").unwrap_err().to_string();
        assert!(e.contains("t.csv") && e.contains("'c'"), "{e}");
    }

    #[test]
    fn rows_by_name_agree_with_the_table() {
        let t = table();
        let rows = t.to_rows();
        assert_eq!(rows.len(), 2);
        assert_eq!(row_num(&rows[0], "a").unwrap(), Some(1.5));
        assert_eq!(row_num(&rows[0], "b").unwrap(), None);
        assert!(row_num(&rows[1], "a").is_err());
        assert!(row_num(&rows[1], "zz").is_err());
    }

    #[test]
    fn comment_lines_are_skipped() {
        let dir = std::env::temp_dir().join(format!("hygrobond-csv-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("c.csv");
        std::fs::write(&p, "# a comment\nx,y\n1,2\n# another\n3,4\n").unwrap();
        let t = read_csv(&p).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(t.source, "c.csv");
        assert_eq!(t.headers, ["x", "y"]);
        assert_eq!(t.rows, [["1", "2"], ["3", "4"]]);
    }
}
