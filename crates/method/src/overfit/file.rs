//! The overfitted file (safetensors): written atomically, read back with
//! every check (format, model, shapes, finite values).

use super::network::{copy_of, OverfitOptions, OverfitRecord, Overfitted, FORMAT_VERSION};
use crate::error::MethodError;
use neuform_data::prepare::PreparedShape;
use neuform_geometry::Cuboid;
use neuform_model::checkpoint::LoadedModel;
use std::collections::HashMap;
use std::path::Path;
use tch::{Kind, Tensor};

fn tensor_bytes(t: &Tensor) -> (Vec<usize>, Vec<u8>) {
    let t = t.to(tch::Device::Cpu).to_kind(Kind::Float).contiguous();
    let values: Vec<f32> = Vec::try_from(t.flatten(0, -1)).expect("a float tensor");
    (t.size().iter().map(|&d| d as usize).collect(), values.iter().flat_map(|v| v.to_le_bytes()).collect())
}

impl Overfitted {
    /// Writes the file atomically.
    pub fn save(&self, path: &Path) -> Result<(), MethodError> {
        // Per tensor: its name, shape and little-endian f32 bytes.
        type Named = Vec<(String, (Vec<usize>, Vec<u8>))>;
        let mut named: Named = self
            .vs
            .variables()
            .into_iter()
            .filter(|(n, _)| n.starts_with("query.") || n.starts_with("occupancy."))
            .map(|(n, t)| (n, tensor_bytes(&t)))
            .collect();
        named.push(("frozen.features".into(), tensor_bytes(&self.features)));
        named.push(("frozen.latents".into(), tensor_bytes(&self.latents)));
        named.sort_by(|a, b| a.0.cmp(&b.0));
        let views: Vec<(String, safetensors::tensor::TensorView)> = named
            .iter()
            .map(|(n, (shape, data))| {
                (
                    n.clone(),
                    safetensors::tensor::TensorView::new(safetensors::Dtype::F32, shape.clone(), data)
                        .expect("shape matches data"),
                )
            })
            .collect();
        let meta: HashMap<String, String> =
            [("neuform_overfit".to_string(), serde_json::to_string(&self.record).unwrap())].into();
        let bytes = safetensors::serialize(views, Some(meta)).map_err(|e| MethodError::file(path, e))?;
        Ok(neuform_geometry::write_atomic(path, &bytes)?)
    }

    /// Reads a file made from `generalizable`; refuses one made from another
    /// model, a corrupt one, or one of another format.
    pub fn load(path: &Path, generalizable: &LoadedModel) -> Result<Self, MethodError> {
        let bad = |m: String| MethodError::file(path, m);
        let bytes = std::fs::read(path).map_err(|e| bad(e.to_string()))?;
        let st =
            safetensors::SafeTensors::deserialize(&bytes).map_err(|e| bad(format!("not an overfitted file: {e}")))?;
        let (_, header) = safetensors::SafeTensors::read_metadata(&bytes).map_err(|e| bad(e.to_string()))?;
        let text = header
            .metadata()
            .as_ref()
            .and_then(|m| m.get("neuform_overfit"))
            .ok_or_else(|| bad("not an overfitted file (no neuform_overfit record)".into()))?;
        let record: OverfitRecord = serde_json::from_str(text).map_err(|e| bad(format!("unreadable record: {e}")))?;
        if record.format_version != FORMAT_VERSION {
            return Err(bad(format!(
                "format version {}, this build reads {FORMAT_VERSION}: overfit again",
                record.format_version
            )));
        }
        if record.model_hash != generalizable.hash {
            return Err(MethodError::Mismatch(format!(
                "{}: made from another generalizable model (its hash {}, the model at {} has {}): overfit the shape \
                 again with this model",
                path.display(),
                record.model_hash,
                generalizable.dir.display(),
                generalizable.hash
            )));
        }
        let (vs, net) = copy_of(generalizable)?;
        let read = |name: &str| -> Result<Tensor, MethodError> {
            let t = st.tensor(name).map_err(|e| bad(format!("{name}: {e}")))?;
            if t.dtype() != safetensors::Dtype::F32 {
                return Err(bad(format!("{name} is {:?}, not F32", t.dtype())));
            }
            let values: Vec<f32> =
                t.data().chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
            if let Some(k) = values.iter().position(|v| !v.is_finite()) {
                // A diverged or damaged file would give an empty or garbage mesh, silently.
                return Err(bad(format!("{name} holds a non-finite value ({} at index {k})", values[k])));
            }
            let shape: Vec<i64> = t.shape().iter().map(|&d| d as i64).collect();
            Ok(Tensor::from_slice(&values).view(shape.as_slice()).to(generalizable.vs.device()))
        };
        let mut vars = vs.variables();
        let mut expected = 0;
        tch::no_grad(|| -> Result<(), MethodError> {
            for (name, v) in vars.iter_mut().filter(|(n, _)| n.starts_with("query.") || n.starts_with("occupancy.")) {
                let t = read(name)?;
                if t.size() != v.size() {
                    return Err(bad(format!("{name} has shape {:?}, the model wants {:?}", t.size(), v.size())));
                }
                v.copy_(&t);
                expected += 1;
            }
            Ok(())
        })?;
        if st.len() != expected + 2 {
            return Err(bad(format!(
                "{} tensors where {} were expected: a file from another model?",
                st.len(),
                expected + 2
            )));
        }
        let n = record.frozen_cuboids.len() as i64;
        let d = generalizable.config.model.width;
        let features = read("frozen.features")?;
        let latents = read("frozen.latents")?;
        if features.size() != [n, d] || latents.size() != [n, d] || record.part_names.len() as i64 != n {
            return Err(bad(format!(
                "the frozen part set is inconsistent ({n} cuboids, features {:?}, latents {:?})",
                features.size(),
                latents.size()
            )));
        }
        Ok(Self { vs, net, features, latents, record })
    }

    /// A cached overfitted file, when it was made with this model and these
    /// options from this part set and these samples (`None` otherwise: overfit again).
    pub fn load_matching(
        path: &Path,
        generalizable: &LoadedModel,
        prepared: &PreparedShape,
        options: &OverfitOptions,
    ) -> Option<Self> {
        let mut o = Self::load(path, generalizable).ok()?;
        // A file trained alike serves, and blends as asked.
        let trained_alike = o.record.options.trained() == options.trained();
        o.record.options.kept_ends = options.kept_ends;
        let same_samples = o.record.samples == prepared.samples_hash();
        (trained_alike && same_samples && o.check_shape(&prepared.id, &prepared.cuboids).is_ok()).then_some(o)
    }

    /// Blends this file's scaled parts with ends kept within `kept_ends` of
    /// their faces ([`OverfitOptions::kept_ends`]) in place of what it was
    /// overfitted with: they are used only when blending, so the weights
    /// serve any. Below 0, or not finite, is an error.
    pub fn blend_with_kept_ends(&mut self, kept_ends: f64) -> Result<(), MethodError> {
        crate::defaults::check_kept_ends("--kept-ends", kept_ends).map_err(MethodError::Overfit)?;
        self.record.options.kept_ends = kept_ends;
        Ok(())
    }

    /// Refuses to blend with a shape other than the one overfitted: the
    /// part count and every cuboid must match.
    pub fn check_shape(&self, id: &str, cuboids: &[Cuboid]) -> Result<(), MethodError> {
        let mine = self.cuboids();
        let same = mine.len() == cuboids.len()
            && mine.iter().zip(cuboids).all(|(a, b)| a.code().iter().zip(b.code()).all(|(x, y)| (x - y).abs() < 1e-5));
        if same {
            Ok(())
        } else {
            Err(MethodError::Mismatch(format!(
                "the overfitted file was made from shape {} ({} parts), not from {id} ({} parts, or other cuboids)",
                self.record.shape_id,
                mine.len(),
                cuboids.len()
            )))
        }
    }
}

/// Reads only the record of an overfitted file (to find its model before loading it).
pub fn read_record(path: &Path) -> Result<OverfitRecord, MethodError> {
    let bad = |m: String| MethodError::file(path, m);
    let bytes = std::fs::read(path).map_err(|e| bad(e.to_string()))?;
    let (_, header) =
        safetensors::SafeTensors::read_metadata(&bytes).map_err(|e| bad(format!("not an overfitted file: {e}")))?;
    let text = header
        .metadata()
        .as_ref()
        .and_then(|m| m.get("neuform_overfit"))
        .ok_or_else(|| bad("not an overfitted file (no neuform_overfit record)".into()))?;
    serde_json::from_str(text).map_err(|e| bad(format!("unreadable record: {e}")))
}
