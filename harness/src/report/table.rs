//! Fixed-width text tables: the cells the comparisons and the sweeps print.

/// `x` right-aligned in `width` with `prec` decimals; `-` where there is no value.
pub fn opt_f64(x: Option<f64>, width: usize, prec: usize) -> String {
    match x {
        Some(v) => format!("{v:>width$.prec$}"),
        None => format!("{:>width$}", "-"),
    }
}

/// A step number, or `none_text` where there is none.
pub fn opt_step(s: Option<u64>, none_text: &str) -> String {
    s.map_or(none_text.into(), |s| s.to_string())
}

/// One line of cells, each right-aligned in its width and followed by a
/// space, then a newline.
pub fn right_aligned_row<S: AsRef<str>>(cells: &[S], widths: &[usize]) -> String {
    let mut s = String::new();
    for (t, &w) in cells.iter().zip(widths) {
        s.push_str(&format!("{:>w$} ", t.as_ref()));
    }
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_values_keep_the_column_width() {
        assert_eq!(opt_f64(Some(1.23456), 8, 3), "   1.235");
        assert_eq!(opt_f64(None, 8, 3), "       -");
        assert_eq!(opt_f64(Some(-0.5), 6, 1), "  -0.5");
    }

    #[test]
    fn steps_and_rows() {
        assert_eq!(opt_step(Some(42), "none"), "42");
        assert_eq!(opt_step(None, "-"), "-");
        assert_eq!(right_aligned_row(&["a", "bc"], &[3, 4]), "  a   bc \n");
    }
}
