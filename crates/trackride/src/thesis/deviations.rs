//! The known-deviation classes of the transmissibility and frequency tables
//! (`tests/data/known_deviations_transmissibility.csv`).

use super::tables::KNOWN_DEVIATIONS_TRANSMISSIBILITY;

/// A class of entries of one table that trackride does not reproduce within tolerance, with
/// the reason and the band of errors it was measured to hold.
#[derive(Debug, Clone, PartialEq)]
pub struct DeviationClass {
    /// Thesis table, e.g. `4.8`.
    pub table: String,
    /// Entry pattern: whitespace-separated tokens matched one to one against the entry label;
    /// a token is `*` (anything) or alternatives separated by `|` (e.g. `III|IV`).
    pub entry: String,
    /// Band of the relative errors (fractions) the class holds; an entry without an error
    /// (no peak, overdamped) is held when the band is unbounded below and above.
    pub error_band: (f64, f64),
    /// Why.
    pub reason: String,
}

impl DeviationClass {
    /// Whether `entry` of `table` falls in the class.
    pub fn matches(&self, table: &str, entry: &str) -> bool {
        let tokens: Vec<&str> = entry.split_whitespace().collect();
        let pattern: Vec<&str> = self.entry.split_whitespace().collect();
        self.table == table
            && tokens.len() == pattern.len()
            && pattern.iter().zip(&tokens).all(|(p, t)| *p == "*" || p.split('|').any(|a| a == *t))
    }

    /// Whether the class's band holds `error`.
    pub fn holds(&self, error: Option<f64>) -> bool {
        match error {
            Some(e) => (self.error_band.0..=self.error_band.1).contains(&e),
            None => self.error_band.0 == f64::NEG_INFINITY && self.error_band.1 == f64::INFINITY,
        }
    }
}

/// The classes, in file order. Columns: `table,entry,error_min_pct,error_max_pct,reason`
/// (`-inf`/`inf` for an open band).
pub fn deviation_classes() -> Vec<DeviationClass> {
    let t = KNOWN_DEVIATIONS_TRANSMISSIBILITY;
    t.rows()
        .into_iter()
        .filter_map(|r| {
            let pct = |k: &str| t.number(&r, k).ok().map(|x| x / 100.0);
            Some(DeviationClass {
                table: r.get("table")?.clone(),
                entry: r.get("entry")?.clone(),
                error_band: (pct("error_min_pct")?, pct("error_max_pct")?),
                reason: r.get("reason")?.clone(),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patterns_match_token_by_token() {
        let c = DeviationClass {
            table: "4.8".into(),
            entry: "III|IV m113a1 * hull_pitch low".into(),
            error_band: (-0.6, -0.1),
            reason: String::new(),
        };
        assert!(c.matches("4.8", "III m113a1 c=5000 hull_pitch low"));
        assert!(!c.matches("4.9", "III m113a1 c=5000 hull_pitch low"));
        assert!(!c.matches("4.8", "II m113a1 c=5000 hull_pitch low"));
        assert!(!c.matches("4.8", "III m113a1 c1=1 c2=2 hull_pitch low"));
        assert!(c.holds(Some(-0.3)) && !c.holds(Some(-0.05)) && !c.holds(None));
    }

    #[test]
    fn every_class_parses() {
        let text_rows = KNOWN_DEVIATIONS_TRANSMISSIBILITY.rows().len();
        assert_eq!(deviation_classes().len(), text_rows);
    }
}
