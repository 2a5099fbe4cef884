//! The known-deviation classes: the entries of the published tables that trackride does not
//! reproduce within tolerance, each with its reason and the band of errors it was measured to
//! hold. Two lists, one rule: `tests/data/known_deviations_transmissibility.csv` (Tables 4.5a,
//! 4.5b, 4.6–4.11, 4.17) and `tests/data/known_deviations_absorbed_power.csv` (Tables 5.2–5.5).

use super::ThesisError;
use super::tables::{KNOWN_DEVIATIONS_ABSORBED_POWER, KNOWN_DEVIATIONS_TRANSMISSIBILITY, ReferenceTable, Row};

/// The `table` of every absorbed-power class: the classes of
/// `known_deviations_absorbed_power.csv` hold across Tables 5.2–5.5 (one table per model).
pub const ABSORBED_POWER_TABLES: &str = "5.2-5.5";

/// A class of entries of one table that trackride does not reproduce within tolerance, with
/// the reason and the band of errors it was measured to hold.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DeviationClass {
    /// Thesis table, e.g. `4.8` (or [`ABSORBED_POWER_TABLES`]).
    pub table: String,
    /// Entry pattern: whitespace-separated tokens matched one to one against the entry label;
    /// a token is `*` (anything) or alternatives separated by `|` (e.g. `III|IV`).
    pub entry: String,
    /// Band of the relative errors the class holds, in percent as the file writes it; an
    /// entry without an error (no peak, overdamped) is held when the band is unbounded below
    /// and above.
    pub error_band_pct: (f64, f64),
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

    /// Whether the class's band holds `error` (a fraction).
    pub fn holds(&self, error: Option<f64>) -> bool {
        let (lo, hi) = self.error_band_pct;
        match error {
            Some(e) => (lo / 100.0..=hi / 100.0).contains(&e),
            None => lo == f64::NEG_INFINITY && hi == f64::INFINITY,
        }
    }
}

/// The class of the first of `classes` that matches `entry` of `table` and holds its error.
pub fn known_deviation<'c>(
    classes: &'c [DeviationClass],
    table: &str,
    entry: &str,
    error: Option<f64>,
) -> Option<&'c DeviationClass> {
    classes.iter().find(|c| c.matches(table, entry) && c.holds(error))
}

/// The classes of the frequency and transmissibility tables, in file order. Columns:
/// `table,entry,error_min_pct,error_max_pct,reason` (`-inf`/`inf` for an open band).
pub fn deviation_classes() -> Result<Vec<DeviationClass>, ThesisError> {
    let t = KNOWN_DEVIATIONS_TRANSMISSIBILITY;
    t.rows()
        .iter()
        .map(|r| class(&t, r, t.cell(r, "table")?.to_string(), t.cell(r, "entry")?.to_string(), "error_"))
        .collect()
}

/// The classes of Tables 5.2–5.5, in file order, as classes of [`ABSORBED_POWER_TABLES`]
/// over the entry labels `model vehicle terrain axis band` (the band's upper edge in Hz).
/// Columns: `models,vehicles,terrains,axes,bands,min_pct,max_pct,reason`.
pub fn absorbed_power_deviation_classes() -> Result<Vec<DeviationClass>, ThesisError> {
    let t = KNOWN_DEVIATIONS_ABSORBED_POWER;
    t.rows()
        .iter()
        .map(|r| {
            let fields = ["models", "vehicles", "terrains", "axes", "bands"]
                .iter()
                .map(|k| t.cell(r, k))
                .collect::<Result<Vec<&str>, _>>()?;
            class(&t, r, ABSORBED_POWER_TABLES.to_string(), fields.join(" "), "")
        })
        .collect()
}

/// One class from a row whose band is in the columns `{prefix}min_pct` and `{prefix}max_pct`.
fn class(
    t: &ReferenceTable,
    r: &Row,
    table: String,
    entry: String,
    prefix: &str,
) -> Result<DeviationClass, ThesisError> {
    let pct = |k: &str| t.number(r, &format!("{prefix}{k}_pct"));
    Ok(DeviationClass {
        table,
        entry,
        error_band_pct: (pct("min")?, pct("max")?),
        reason: t.cell(r, "reason")?.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patterns_match_token_by_token() {
        let c = DeviationClass {
            table: "4.8".into(),
            entry: "III|IV m113a1 * hull_pitch low".into(),
            error_band_pct: (-60.0, -10.0),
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
        assert_eq!(deviation_classes().unwrap().len(), KNOWN_DEVIATIONS_TRANSMISSIBILITY.rows().len());
        let power = absorbed_power_deviation_classes().unwrap();
        assert_eq!(power.len(), KNOWN_DEVIATIONS_ABSORBED_POWER.rows().len());
        // `*,m113a1,belgian-pave,*,10,-51,-13,…`
        assert_eq!(power[0].entry, "* m113a1 belgian-pave * 10");
        assert_eq!(power[0].error_band_pct, (-51.0, -13.0));
        assert!(power[0].matches(ABSORBED_POWER_TABLES, "III m113a1 belgian-pave horizontal 10"));
        assert!(!power[0].matches(ABSORBED_POWER_TABLES, "III m113a1 belgian-pave horizontal 20"));
    }
}
