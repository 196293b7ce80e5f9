//! The rules a spec carries, re-checked by the checker of `asmc check`, so that a spec edited
//! by hand (a negative head joint, a joint range upside down) does not verify on rules no rule
//! file could give.

use super::Report;
use crate::asmrep::AsmRep;
use crate::check::rule_file::recheck;
use crate::codes::Code;

/// Every error the checker finds in the spec's rules.
pub(super) fn rules_check(rules: &AsmRep, r: &mut Report) {
    for d in recheck(rules) {
        r.fail(
            Code::E0630,
            format_args!("the spec's rules do not check: {}", d.message),
        );
    }
}
