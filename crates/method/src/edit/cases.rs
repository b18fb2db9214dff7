//! Labelled edit cases (`neuform eval edit --edits`): each a label and its
//! edits, read from one file and checked before any work.

use super::error::EditError;
use super::file::{read_toml_or_json, Edit, EditFile};
use super::parts::resolve;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A labelled list of edit cases (`neuform eval edit --edits FILE`): each
/// case is an edit file of its own, scored separately on every shape that
/// has the parts it names.
///
/// ```toml
/// [[case]]
/// label = "legs 1.5x"
/// [[case.edit]]
/// parts = ["leg"]
/// scale = [1.0, 1.5, 1.0]
/// pivot = "top"
/// ```
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EditCases {
    #[serde(default, rename = "case")]
    pub cases: Vec<EditCase>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EditCase {
    pub label: String,
    #[serde(default, rename = "edit")]
    pub edits: Vec<Edit>,
}

impl EditCases {
    /// Reads a `.toml` or `.json` file of cases, checking every edit's
    /// values (not yet its parts, which depend on the shape): an error
    /// names the file, the case and the edit.
    pub fn read(path: &Path) -> Result<Self, EditError> {
        let file = |message: String| EditError::File { path: path.display().to_string(), message };
        let parsed: Self = read_toml_or_json(path, "file of edit cases")?;
        if parsed.cases.is_empty() {
            return Err(file("no [[case]] in the file".into()));
        }
        for (k, c) in parsed.cases.iter().enumerate() {
            let case = format!("case {} ({:?})", k + 1, c.label);
            if c.label.trim().is_empty() {
                return Err(file(format!("{case}: a case needs a label")));
            }
            if c.edits.is_empty() {
                return Err(file(format!("{case}: no [[case.edit]]")));
            }
            for (j, e) in c.edits.iter().enumerate() {
                e.validate().map_err(|m| file(format!("{case}, edit {}: {m}", j + 1)))?;
            }
        }
        Ok(parsed)
    }

    /// The cases whose every part reference exists among `names`, as edit files.
    pub fn applicable(&self, names: &[String]) -> Vec<(String, EditFile)> {
        self.cases
            .iter()
            .filter(|c| c.edits.iter().all(|e| resolve(&e.parts, names).is_ok()))
            .map(|c| (c.label.clone(), EditFile { edits: c.edits.clone() }))
            .collect()
    }
}
