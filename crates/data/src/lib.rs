//! Part-annotated shapes for neuform: read PartNet, generate procedural
//! furniture, and prepare both into one training-sample format.

pub mod procedural;
