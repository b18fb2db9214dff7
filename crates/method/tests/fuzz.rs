//! The readers of users' files, fuzzed: valid inputs (meshes in each format,
//! a PartNet folder's tree, edit files as TOML and JSON, a safetensors file),
//! mutated by proptest (bytes flipped, set, inserted, deleted, duplicated,
//! cut short, numbers replaced by huge, negative, NaN or overflowing ones),
//! and plain random bytes, go through the same functions the commands use.
//! Each must answer (a value or an error) without a panic or an abort, in
//! bounded time; proptest shrinks a failing case to a small one.

use glam::DVec3;
use neuform_geometry::io::{obj_to_bytes, ply_to_bytes, read_mesh, read_parts, stl_to_bytes, write_mesh};
use neuform_geometry::mesh::TriMesh;
use proptest::prelude::*;
use std::path::Path;
use std::time::{Duration, Instant};

/// Cases per test; `PROPTEST_CASES` overrides it.
const CASES: u32 = 1000;
/// Time any one input may take (generous for a loaded 2-core machine).
const LIMIT: Duration = Duration::from_secs(3);

#[derive(Clone, Debug)]
enum Mutation {
    Flip(usize, u8),
    Set(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Duplicate(usize, usize, usize),
    Truncate(usize),
    Number(usize, usize),
}

/// Numbers that break readers that trust them: counts, sizes, indices.
const NUMBERS: [&str; 10] =
    ["1e308", "-1e308", "nan", "inf", "99999999999", "-1", "0", "4294967296", "18446744073709551615", "2147483648"];

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 0u8..8).prop_map(|(p, b)| Mutation::Flip(p, b)),
        (any::<usize>(), any::<u8>()).prop_map(|(p, b)| Mutation::Set(p, b)),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..16)).prop_map(|(p, b)| Mutation::Insert(p, b)),
        (any::<usize>(), 1usize..64).prop_map(|(p, n)| Mutation::Delete(p, n)),
        (any::<usize>(), 1usize..256, any::<usize>()).prop_map(|(p, n, at)| Mutation::Duplicate(p, n, at)),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), 0..NUMBERS.len()).prop_map(|(p, k)| Mutation::Number(p, k)),
    ]
}

fn mutate(seed: &[u8], mutations: &[Mutation]) -> Vec<u8> {
    let mut b = seed.to_vec();
    for m in mutations {
        let at = |p: usize, len: usize| if len == 0 { 0 } else { p % len };
        match m {
            Mutation::Flip(p, bit) if !b.is_empty() => {
                let i = at(*p, b.len());
                b[i] ^= 1 << bit;
            }
            Mutation::Set(p, v) if !b.is_empty() => {
                let i = at(*p, b.len());
                b[i] = *v;
            }
            Mutation::Insert(p, bytes) => {
                let i = at(*p, b.len() + 1);
                b.splice(i..i, bytes.iter().copied());
            }
            Mutation::Delete(p, n) if !b.is_empty() => {
                let i = at(*p, b.len());
                b.drain(i..(i + n).min(b.len()));
            }
            Mutation::Duplicate(p, n, to) if !b.is_empty() => {
                let i = at(*p, b.len());
                let piece: Vec<u8> = b[i..(i + n).min(b.len())].to_vec();
                let j = at(*to, b.len() + 1);
                b.splice(j..j, piece);
            }
            Mutation::Truncate(p) => {
                let n = at(*p, b.len() + 1);
                b.truncate(n);
            }
            Mutation::Number(p, k) => {
                // Replaces the run of digits at or after p (text formats, headers).
                let i = at(*p, b.len() + 1);
                let start = (i..b.len()).find(|&j| b[j].is_ascii_digit()).unwrap_or(b.len());
                let end = (start..b.len()).find(|&j| !b[j].is_ascii_digit() && b[j] != b'.').unwrap_or(b.len());
                b.splice(start..end, NUMBERS[*k].bytes());
            }
            _ => {}
        }
    }
    b
}

fn chair_mesh() -> TriMesh {
    let mut m = TriMesh::axis_aligned_box(DVec3::new(-0.25, 0.40, -0.25), DVec3::new(0.25, 0.45, 0.25), 0);
    m.append(&TriMesh::axis_aligned_box(DVec3::new(-0.25, 0.45, -0.25), DVec3::new(0.25, 0.95, -0.2), 1));
    m.append(&TriMesh::axis_aligned_box(DVec3::new(-0.23, 0.0, -0.23), DVec3::new(-0.17, 0.4, -0.17), 2));
    m
}

/// Writes `bytes` to `dir/name` and times `read` on it.
fn timed(dir: &Path, name: &str, bytes: &[u8], read: impl FnOnce(&Path)) -> Result<(), TestCaseError> {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    let t = Instant::now();
    read(&path);
    prop_assert!(t.elapsed() < LIMIT, "{name} took {:?}", t.elapsed());
    Ok(())
}

/// The same cases on every run (CI's answer must not depend on luck);
/// `PROPTEST_RNG_SEED` and `PROPTEST_CASES` explore further.
fn config() -> ProptestConfig {
    ProptestConfig {
        cases: CASES,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(20261215),
        ..ProptestConfig::default()
    }
}

/// An ASCII PLY with a part label, as other tools write them.
const ASCII_PLY: &str =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
element face 2\nproperty list uchar int vertex_indices\nproperty int part\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n\
3 0 1 2 0\n3 0 1 3 1\n";

proptest! {
    #![proptest_config(config())]

    #[test]
    fn mesh_readers_answer_any_bytes(format in 0usize..5, mutations in prop::collection::vec(mutation(), 1..8)) {
        let m = chair_mesh();
        let (name, seed): (&str, Vec<u8>) = match format {
            0 => ("m.obj", obj_to_bytes(&m)),
            1 => ("m.ply", ply_to_bytes(&m)),
            2 => ("m.ply", ASCII_PLY.as_bytes().to_vec()),
            3 => ("m.stl", stl_to_bytes(&m)),
            _ => ("m.glb", neuform_geometry::io::glb_to_bytes(&m)),
        };
        let dir = tempfile::tempdir().unwrap();
        let bytes = mutate(&seed, &mutations);
        timed(dir.path(), name, &bytes, |p| {
            let _ = read_mesh(p);
            let _ = read_parts(p);
        })?;
    }

    #[test]
    fn mesh_readers_answer_random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..2048), format in 0usize..4) {
        let name = ["r.obj", "r.ply", "r.stl", "r.glb"][format];
        let dir = tempfile::tempdir().unwrap();
        let mut b = bytes;
        // Give the binary readers their magic, so that the bytes reach their parsers.
        match format {
            1 => b.splice(0..0, b"ply\nformat binary_little_endian 1.0\n".iter().copied()).for_each(drop),
            3 => b.splice(0..0, b"glTF\x02\0\0\0".iter().copied()).for_each(drop),
            _ => {}
        }
        timed(dir.path(), name, &b, |p| {
            let _ = read_mesh(p);
            let _ = read_parts(p);
        })?;
    }

    #[test]
    fn partnet_folders_answer_any_tree(which in 0usize..2, mutations in prop::collection::vec(mutation(), 1..8)) {
        let dir = tempfile::tempdir().unwrap();
        let shape = dir.path().join("shape");
        let m = chair_mesh();
        let parts: Vec<(Vec<String>, TriMesh)> = m
            .parts()
            .into_iter()
            .map(|p| {
                let name = ["chair_seat", "chair_back", "leg"][p as usize];
                let h = if name == "leg" {
                    vec!["chair_base".into(), "regular_leg_base".into(), "leg".into()]
                } else {
                    vec![name.to_string()]
                };
                (h, m.part_submesh(p))
            })
            .collect();
        let to_write: Vec<_> = parts
            .iter()
            .map(|(h, mesh)| neuform_data::partnet::PartToWrite { hierarchy: h, mesh })
            .collect();
        let meta = neuform_data::partnet::Meta { anno_id: "s".into(), model_id: String::new(), model_cat: "chair".into() };
        neuform_data::partnet::write_shape(&shape, &meta, &to_write, &[]).unwrap();
        let file = ["result_after_merging.json", "meta.json"][which];
        let seed = std::fs::read(shape.join(file)).unwrap();
        let bytes = mutate(&seed, &mutations);
        timed(&shape, file, &bytes, |_| {
            let _ = neuform_data::partnet::read_shape(&shape);
        })?;
    }

    #[test]
    fn edit_files_answer_any_text(json in any::<bool>(), mutations in prop::collection::vec(mutation(), 1..8)) {
        let toml = "[[edit]]\nparts = [\"leg\", 2]\nscale = [1.0, 1.3, 1.0]\npivot = \"top\"\nsymmetric = true\n\n\
                    [[edit]]\nparts = [1]\ntranslate = [0.0, 0.1, 0.0]\nrotate = { axis = [0.0, 1.0, 0.0], degrees = 15.0 }\n";
        let json_text = r#"{"edit": [{"parts": ["leg"], "scale": [1.0, 1.3, 1.0], "pivot": [0.0, 0.4, 0.0]}]}"#;
        let (name, seed) = if json { ("e.json", json_text) } else { ("e.toml", toml) };
        let dir = tempfile::tempdir().unwrap();
        let bytes = mutate(seed.as_bytes(), &mutations);
        let m = chair_mesh();
        let cuboids: Vec<_> = m
            .parts()
            .into_iter()
            .map(|p| neuform_geometry::obb::oriented_bounding_box(&m.part_submesh(p).vertices).unwrap())
            .collect();
        let names: Vec<String> = ["chair_seat", "chair_back", "leg"].map(String::from).to_vec();
        timed(dir.path(), name, &bytes, |p| {
            if let Ok(edits) = neuform_method::edit::EditFile::read(p) {
                let _ = edits.apply(&cuboids, &names);
            }
            let _ = neuform_method::edit::EditCases::read(p);
        })?;
    }

    #[test]
    fn safetensors_headers_answer_any_bytes(mutations in prop::collection::vec(mutation(), 1..6)) {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("w.safetensors");
        let tensors = [("a.weight".to_string(), tch::Tensor::ones([3, 4], (tch::Kind::Float, tch::Device::Cpu)))];
        tch::Tensor::write_safetensors(&tensors, &path).unwrap();
        let seed = std::fs::read(&path).unwrap();
        // Mostly the header: the length prefix and the JSON after it.
        let bytes = mutate(&seed, &mutations);
        timed(dir.path(), "w.safetensors", &bytes, |p| {
            let _ = tch::Tensor::read_safetensors(p);
        })?;
    }
}

#[test]
fn the_seeds_themselves_read_back() {
    // Each fuzzed reader takes its unmutated seed: the mutations start from valid inputs.
    let dir = tempfile::tempdir().unwrap();
    let m = chair_mesh();
    for ext in ["obj", "ply", "stl", "glb"] {
        let p = dir.path().join(format!("m.{ext}"));
        write_mesh(&p, &m).unwrap();
        assert_eq!(read_mesh(&p).unwrap().faces.len(), m.faces.len(), "{ext}");
    }
    let p = dir.path().join("a.ply");
    std::fs::write(&p, ASCII_PLY).unwrap();
    assert_eq!(read_parts(&p).unwrap().len(), 2);
}

#[test]
fn headers_claiming_huge_counts_are_errors_without_the_memory() {
    // An allocation of the claimed size would abort the process (no Result can catch that).
    let dir = tempfile::tempdir().unwrap();
    let header = |format: &str, count: &str| {
        format!(
            "ply\nformat {format} 1.0\nelement vertex {count}\nproperty float x\nproperty float y\nproperty float z\n\
             element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"
        )
    };
    for (format, count) in [("binary_little_endian", "4000000000"), ("ascii", "18446744073709551615")] {
        let p = dir.path().join("huge.ply");
        std::fs::write(&p, header(format, count)).unwrap();
        assert!(read_mesh(&p).is_err(), "{format} {count}");
        assert!(read_parts(&p).is_err());
    }
    // A glTF accessor claiming four billion vertices in a 96-byte buffer.
    let m = chair_mesh();
    let glb = neuform_geometry::io::glb_to_bytes(&m);
    let text = String::from_utf8_lossy(&glb).into_owned();
    let count = text.find("\"count\":").map(|i| i + 8).unwrap();
    let end = count + text[count..].find(',').unwrap();
    let mut bytes = glb.clone();
    let huge = b"4000000000";
    bytes.splice(count..end, huge.iter().copied());
    // The JSON chunk grew: keep the container's lengths consistent enough to parse.
    let grow = huge.len() as i64 - (end - count) as i64;
    for at in [8usize, 12] {
        let v = u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as i64 + grow;
        bytes[at..at + 4].copy_from_slice(&(v as u32).to_le_bytes());
    }
    let p = dir.path().join("huge.glb");
    std::fs::write(&p, &bytes).unwrap();
    let _ = read_mesh(&p);
    let _ = read_parts(&p);
}
