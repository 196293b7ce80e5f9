//! Material layers: IfcMaterialLayerSetUsage (LayerSetDirection, DirectionSense,
//! OffsetFromReferenceLine) over an IfcMaterialLayerSet of IfcMaterialLayers, on the wall or
//! (for the layer set alone) on its type.

use super::attr::{related, Ent};
use super::relations::Relations;
use super::Model;
use crate::diagnostic::Diagnostic;

/// A wall's layers as far as the geometry needs them (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layers {
    /// Sum of the layer thicknesses.
    pub thickness: f64,
    /// Where the layers lie across the axis, when a usage says so.
    pub usage: Option<Usage>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Usage {
    /// Layers stacked along +y of the axis (`POSITIVE`) or −y (`NEGATIVE`).
    pub positive: bool,
    /// Signed distance from the axis to the first layer's face, along y.
    pub offset: f64,
}

impl Usage {
    /// The layers' extent across the axis, `(y_min, y_max)`.
    pub fn span(&self, thickness: f64) -> (f64, f64) {
        if self.positive {
            (self.offset, self.offset + thickness)
        } else {
            (self.offset - thickness, self.offset)
        }
    }
}

const LAYER_SETS: &[&str] = &["IFCMATERIALLAYERSET"];

impl<'f> Model<'f> {
    /// The layers of `element`, from its own association or, failing that, its type's.
    /// `None` when neither is a layer set (a plain material, a list, constituents).
    pub fn layers(&self, element: &Ent<'f>, relations: &Relations) -> Result<Option<Layers>, Diagnostic> {
        let mut owners = vec![element.id()];
        if let Some(&(ty, _)) = relations.types.get(&element.id()) {
            owners.push(ty);
        }
        for owner in owners {
            let Some(&(material, rel_id)) = relations.material.get(&owner) else {
                continue;
            };
            let material = related(self.step, material, rel_id, 5)?;
            if material.is(&["IFCMATERIALLAYERSETUSAGE"]) {
                let direction = material.opt_enum(1, "LayerSetDirection")?;
                let thickness = match material
                    .opt_ref(0, "ForLayerSet")?
                    .and_then(|id| self.layer_sums.get(id))
                {
                    Some(sum) => sum,
                    None => self.layer_sum(&material.follow(self.step, 0, "ForLayerSet", LAYER_SETS)?)?,
                };
                // AXIS3 layers are stacked vertically (slabs): they say nothing across a wall.
                let usage = (direction != Some("AXIS3"))
                    .then(|| -> Result<Usage, Diagnostic> {
                        Ok(Usage {
                            positive: material.opt_enum(2, "DirectionSense")? != Some("NEGATIVE"),
                            offset: material.opt_real(3, "OffsetFromReferenceLine")?.unwrap_or(0.0) * self.mm,
                        })
                    })
                    .transpose()?;
                return Ok(Some(Layers { thickness, usage }));
            }
            if material.is(LAYER_SETS) {
                return Ok(Some(Layers {
                    thickness: self.layer_sum(&material)?,
                    usage: None,
                }));
            }
        }
        Ok(None)
    }

    fn layer_sum(&self, set: &Ent<'f>) -> Result<f64, Diagnostic> {
        let mut sum = 0.0;
        for (id, span) in set.refs(0, "MaterialLayers")? {
            let layer = set.follow_item(self.step, id, span)?;
            sum += layer.real(1, "LayerThickness")? * self.mm;
        }
        self.layer_sums.set(set.id(), sum);
        Ok(sum)
    }
}
