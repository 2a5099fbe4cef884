//! The comparisons of `trackride::thesis` that `trackride reproduce` renders, asserted here by
//! the same rules: the known-deviation list of the frequency and transmissibility tables both
//! ways (every entry beyond its tolerance falls in a class, none is `Outside`, and every class
//! holds at least one such entry, so a class cannot outlive the deviation it explains); the
//! Fig 4.18 check of the linearization; the thesis's transient conclusions.
#![cfg(test)]

use trackride::model::OutputKind;
use trackride::thesis::{self, FindingVerdict, Verdict};

#[test]
fn every_known_deviation_class_is_used_and_nothing_is_outside() {
    let tables = thesis::all_tables().unwrap();
    let outside: Vec<String> = tables
        .iter()
        .flat_map(|t| {
            t.entries.iter().filter(|e| e.verdict == Verdict::Outside).map(move |e| format!("{} {}", t.table, e.entry))
        })
        .collect();
    assert!(outside.is_empty(), "outside: {outside:#?}");
    let classes = thesis::deviation_classes().unwrap();
    for class in &classes {
        let held = tables
            .iter()
            .filter(|t| t.table == class.table)
            .flat_map(|t| &t.entries)
            .filter(|e| {
                e.verdict == Verdict::KnownDeviation && class.matches(&class.table, &e.entry) && class.holds(e.error)
            })
            .count();
        assert!(held > 0, "class {} `{}` holds no deviating entry: remove or narrow it", class.table, class.entry);
    }
    // The reasons are specific: no two classes share one.
    let mut reasons: Vec<&str> = classes.iter().map(|c| c.reason.as_str()).collect();
    reasons.sort_unstable();
    reasons.dedup();
    assert_eq!(reasons.len(), classes.len(), "duplicate reasons");
}

/// Fig 4.18 (Model IV, all nonlinearities but bump stops, in-phase input at the default
/// linearization amplitude): the linearized hull bounce and pitch of every preset hold
/// `thesis::FIG_4_18_BOUNDS` against direct integration; the wheel and arm rows carry no claim.
#[test]
fn fig_4_18_linearization_against_direct_integration() {
    let check = thesis::linearization_check().unwrap();
    assert_eq!(check.rows.len(), thesis::VEHICLES.len() * thesis::FIG_4_18_OUTPUTS.len());
    assert_eq!(check.curves.len(), check.rows.len());
    for r in &check.rows {
        eprintln!(
            "{} {}: median {:.2} %, max {:.2} % at {} Hz, {} of {} settled",
            r.vehicle,
            r.output,
            100.0 * r.median_error,
            100.0 * r.max_error,
            r.frequency_of_max_hz,
            r.settled,
            r.points
        );
        assert_eq!(r.points, check.grid_hz.len());
        let claimed = matches!(r.output, OutputKind::HullBounce | OutputKind::PitchAtFirstStation);
        assert_eq!(r.within_bounds(), claimed.then_some(true), "{} {}", r.vehicle, r.output);
    }
    for c in &check.curves {
        assert_eq!(c.linearized.len(), check.grid_hz.len());
        assert_eq!(c.direct.len(), check.grid_hz.len());
    }
}

/// The thesis's transient conclusions (§6.2.2 (a)–(f)) over the 96 obstacle crossings: every
/// claim speaks of the pairs it should, and the verdicts are those the report shows (where a
/// claim does not hold everywhere, the first counter-example is named).
#[test]
fn transient_findings_over_every_pair() {
    let cases = thesis::transient_cases(None, &|| {}).unwrap();
    assert_eq!(cases.cases.len(), thesis::transient_case_count());
    assert!(cases.history.is_none());
    let findings = thesis::transient_findings(&cases.cases);
    let got: Vec<(&str, usize, usize, FindingVerdict)> =
        findings.iter().map(|f| (f.id.as_str(), f.holds_in, f.pairs.len(), f.verdict)).collect();
    use FindingVerdict::{DoesNotHold, Holds, MostlyHolds};
    assert_eq!(
        got,
        [
            ("(a) semicircles", 11, 24, DoesNotHold),
            ("(a) blocks", 1, 24, DoesNotHold),
            ("(b)", 46, 48, MostlyHolds),
            ("(c)", 32, 48, MostlyHolds),
            ("(d) bounce", 6, 6, Holds),
            ("(d) pitch", 20, 24, MostlyHolds),
            ("(e) bounce", 13, 16, MostlyHolds),
            ("(e) pitch", 10, 16, MostlyHolds),
            ("(e) tracked", 20, 32, MostlyHolds),
            ("(f)", 32, 32, Holds),
        ]
    );
    for f in &findings {
        assert_eq!(f.first_counter_example().is_none(), f.verdict == Holds, "{}", f.id);
    }
}
