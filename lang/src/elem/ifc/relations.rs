//! The objectified relationships extraction follows, read in one pass each: voids (wall →
//! openings), fills (opening → window or door), material associations, type definitions,
//! spatial containment and aggregation (both ways), and the connections between walls.
//!
//! Only the ids are kept; the related instances are decoded when they are used, so that a
//! dangling reference is reported where it matters, naming the relationship.

use super::attr::ent;
use crate::diagnostic::Diagnostic;
use crate::elem::step::FxHashMap;
use crate::elem::step::StepFile;

/// `(related id, relationship id)`.
pub type Related = (u32, u32);

#[derive(Debug, Default)]
pub struct Relations {
    /// Element → its openings (IfcRelVoidsElement), in relationship order.
    pub voids: FxHashMap<u32, Vec<Related>>,
    /// Opening → the element filling it (IfcRelFillsElement).
    pub fills: FxHashMap<u32, Related>,
    /// Object or type → its material select (IfcRelAssociatesMaterial).
    pub material: FxHashMap<u32, Related>,
    /// Object → its type object (IfcRelDefinesByType).
    pub types: FxHashMap<u32, Related>,
    /// Element → the spatial structure containing it (IfcRelContainedInSpatialStructure).
    pub container: FxHashMap<u32, Related>,
    /// Whole → its parts (IfcRelAggregates), e.g. a wall made of layered part walls.
    pub parts: FxHashMap<u32, Vec<Related>>,
    /// Part → its whole (IfcRelAggregates the other way): a space → its storey.
    pub whole: FxHashMap<u32, Related>,
    /// Walls the model says meet (IfcRelConnectsPathElements): relating, related, and the
    /// connection type at each (`ATSTART`, `ATEND`, `ATPATH`), in file order.
    pub path_connections: Vec<(u32, u32, Option<String>, Option<String>)>,
}

impl Relations {
    /// Reads every relationship of the seven kinds. A malformed one is reported in `errors` and
    /// skipped, so that it only affects the elements it relates.
    pub fn read(step: &StepFile, errors: &mut Vec<Diagnostic>) -> Relations {
        let mut r = Relations::default();
        // (entity, relating attribute, related attribute)
        let kinds: [(&str, usize, usize); 7] = [
            ("IFCRELVOIDSELEMENT", 4, 5),
            ("IFCRELFILLSELEMENT", 4, 5),
            ("IFCRELASSOCIATESMATERIAL", 5, 4),
            ("IFCRELDEFINESBYTYPE", 5, 4),
            ("IFCRELCONTAINEDINSPATIALSTRUCTURE", 5, 4),
            ("IFCRELAGGREGATES", 4, 5),
            ("IFCRELCONNECTSPATHELEMENTS", 5, 6),
        ];
        let names = kinds.map(|k| k.0);
        // One pass over the file's instances for all seven kinds.
        for inst in step.instances_of(&names) {
            let Some(&(name, relating_at, related_at)) = kinds.iter().find(|k| k.0 == inst.type_name) else {
                continue;
            };
            let mut read = || -> Result<(), Diagnostic> {
                let rel = ent(step, inst.id, None)?;
                let relating = rel
                    .opt_ref(relating_at, "Relating")?
                    .ok_or_else(|| rel.error(relating_at, "the relating object", "is required"))?;
                let related: Vec<u32> = if rel.is_list(related_at) {
                    rel.refs(related_at, "RelatedObjects")?
                        .map(|(id, _)| id)
                        .collect()
                } else {
                    rel.opt_ref(related_at, "Related")?.into_iter().collect()
                };
                if name == "IFCRELCONNECTSPATHELEMENTS" {
                    // RelatedConnectionType (9), then RelatingConnectionType (10).
                    let at = |i: usize, what: &str| rel.opt_enum(i, what).map(|e| e.map(str::to_string));
                    let (related_end, relating_end) =
                        (at(9, "RelatedConnectionType")?, at(10, "RelatingConnectionType")?);
                    for id in related {
                        r.path_connections
                            .push((relating, id, relating_end.clone(), related_end.clone()));
                    }
                    return Ok(());
                }
                for id in related {
                    match name {
                        "IFCRELVOIDSELEMENT" => r.voids.entry(relating).or_default().push((id, inst.id)),
                        "IFCRELFILLSELEMENT" => {
                            r.fills.entry(relating).or_insert((id, inst.id));
                        }
                        "IFCRELASSOCIATESMATERIAL" => {
                            r.material.entry(id).or_insert((relating, inst.id));
                        }
                        "IFCRELDEFINESBYTYPE" => {
                            r.types.entry(id).or_insert((relating, inst.id));
                        }
                        "IFCRELCONTAINEDINSPATIALSTRUCTURE" => {
                            r.container.entry(id).or_insert((relating, inst.id));
                        }
                        _ => {
                            r.parts.entry(relating).or_default().push((id, inst.id));
                            r.whole.entry(id).or_insert((relating, inst.id));
                        }
                    }
                }
                Ok(())
            };
            if let Err(e) = read() {
                errors.push(e);
            }
        }
        r
    }

    /// The IfcBuildingStorey holding `element` (its name, else its GlobalId): the structure
    /// containing it, or up from there (a space is part of a storey, a part wall of its whole)
    /// by the maps read once, a few steps at most.
    pub fn storey(&self, step: &StepFile, element: u32) -> Option<String> {
        // Storey ⊃ space ⊃ part: deeper nesting than this is not a building's.
        const MAX_STEPS: usize = 8;
        let mut id = element;
        for _ in 0..MAX_STEPS {
            id = self.container.get(&id).or_else(|| self.whole.get(&id))?.0;
            let structure = ent(step, id, None).ok()?;
            if structure.ty() == "IFCBUILDINGSTOREY" {
                return Some(
                    structure
                        .string(2)
                        .filter(|name| !name.is_empty())
                        .unwrap_or_else(|| super::wall::global_id(&structure)),
                );
            }
        }
        None
    }
}
