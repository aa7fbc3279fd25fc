//! Wavefront OBJ files (through tobj) as meshes: polygons triangulated, `vn` and `vt` kept, and,
//! with `smooth`, area-weighted vertex normals computed where the file has none.

use std::io::{BufRead, BufReader, Read};
use std::path::Path;

use glam::{DVec2, DVec3};

use crate::geometry::mesh::{Mesh, MeshTriangle, NONE, TriAttr};

/// Why an OBJ file could not be read: the message, and the line it stopped at if known.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjError {
    pub message: String,
    pub line: Option<usize>,
}

/// Counts the lines tobj has read, so an error can name the one it rejected.
struct Counting<R> {
    inner: R,
    /// Newlines consumed, and whether the last byte consumed was one.
    lines: std::rc::Rc<std::cell::Cell<(usize, bool)>>,
}

impl<R: Read> Read for Counting<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        self.inner.read(buf)
    }
}

impl<R: BufRead> BufRead for Counting<R> {
    fn fill_buf(&mut self) -> std::io::Result<&[u8]> {
        self.inner.fill_buf()
    }

    fn consume(&mut self, amt: usize) {
        if let Ok(buf) = self.inner.fill_buf() {
            let part = &buf[..amt.min(buf.len())];
            if let Some(&last) = part.last() {
                let n = part.iter().filter(|&&b| b == b'\n').count();
                self.lines.set((self.lines.get().0 + n, last == b'\n'));
            }
        }
        self.inner.consume(amt);
    }
}

/// Loads every object of an OBJ file into one mesh.
pub fn load(path: &Path, smooth: bool) -> Result<Mesh, ObjError> {
    let file = std::fs::File::open(path).map_err(|e| ObjError {
        message: format!("cannot open `{}`: {e}", path.display()),
        line: None,
    })?;
    let lines = std::rc::Rc::new(std::cell::Cell::new((0usize, true)));
    let mut reader = Counting {
        inner: BufReader::new(file),
        lines: lines.clone(),
    };
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| {
        // Materials are Prism's to give: an mtllib is ignored.
        Err(tobj::LoadError::GenericFailure)
    })
    .map_err(|e| {
        // tobj fails after reading the bad line: it is the last one consumed.
        let (n, ended) = lines.get();
        ObjError {
            message: describe(&e),
            line: Some(if ended { n.max(1) } else { n + 1 }),
        }
    })?;
    from_models(&models, smooth).ok_or_else(|| ObjError {
        message: "the file has no triangles".into(),
        line: None,
    })
}

fn describe(e: &tobj::LoadError) -> String {
    use tobj::LoadError::*;
    match e {
        PositionParseError => "a vertex position (`v`) is not three numbers".into(),
        NormalParseError => "a normal (`vn`) is not three numbers".into(),
        TexcoordParseError => "a texture coordinate (`vt`) is not numbers".into(),
        FaceParseError => "a face (`f`) cannot be read".into(),
        FaceVertexOutOfBounds => "a face refers to a vertex that does not exist".into(),
        FaceTexCoordOutOfBounds => {
            "a face refers to a texture coordinate that does not exist".into()
        }
        FaceNormalOutOfBounds => "a face refers to a normal that does not exist".into(),
        InvalidPolygon => "a face has fewer than three vertices".into(),
        ReadError => "the file cannot be read as text".into(),
        other => format!("tobj rejects it: {other}"),
    }
}

fn from_models(models: &[tobj::Model], smooth: bool) -> Option<Mesh> {
    let mut tris = Vec::new();
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    for m in models {
        let mesh = &m.mesh;
        let pos: Vec<DVec3> = mesh
            .positions
            .chunks_exact(3)
            .map(|p| DVec3::new(p[0], p[1], p[2]))
            .collect();
        let n_base = normals.len() as u32;
        let uv_base = uvs.len() as u32;
        let has_normals = !mesh.normals.is_empty() && !mesh.normal_indices.is_empty();
        let has_uvs = !mesh.texcoords.is_empty() && !mesh.texcoord_indices.is_empty();
        if has_normals {
            normals.extend(
                mesh.normals
                    .chunks_exact(3)
                    .map(|n| DVec3::new(n[0], n[1], n[2])),
            );
        } else if smooth {
            // Area-weighted vertex normals: the sum of the unnormalised face normals, by OBJ's
            // convention (counter-clockwise faces face out), as `vn` lines would be.
            let mut acc = vec![DVec3::ZERO; pos.len()];
            for f in mesh.indices.chunks_exact(3) {
                let [a, b, c] = [f[0], f[1], f[2]].map(|i| pos[i as usize]);
                let n = (b - a).cross(c - a);
                for &i in f {
                    acc[i as usize] += n;
                }
            }
            normals.extend(acc.into_iter().map(|n| n.normalize_or(DVec3::Y)));
        }
        if has_uvs {
            uvs.extend(
                mesh.texcoords
                    .chunks_exact(2)
                    .map(|t| DVec2::new(t[0], t[1])),
            );
        }
        for (k, f) in mesh.indices.chunks_exact(3).enumerate() {
            let corners = [f[0], f[1], f[2]].map(|i| pos[i as usize]);
            let normal_idx = if has_normals {
                let ni = &mesh.normal_indices[3 * k..3 * k + 3];
                [ni[0] + n_base, ni[1] + n_base, ni[2] + n_base]
            } else if smooth {
                [f[0] + n_base, f[1] + n_base, f[2] + n_base]
            } else {
                [NONE; 3]
            };
            let uv_idx = if has_uvs {
                let ti = &mesh.texcoord_indices[3 * k..3 * k + 3];
                [ti[0] + uv_base, ti[1] + uv_base, ti[2] + uv_base]
            } else {
                [NONE; 3]
            };
            tris.push(MeshTriangle {
                corners,
                attr: TriAttr {
                    normals: normal_idx,
                    uvs: uv_idx,
                    texture: 0,
                },
            });
        }
    }
    if tris.is_empty() {
        return None;
    }
    Some(Mesh::new(tris, normals, uvs, None))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(text: &str) -> tempfile::NamedTempFile {
        let mut f = tempfile::Builder::new().suffix(".obj").tempfile().unwrap();
        std::io::Write::write_all(&mut f, text.as_bytes()).unwrap();
        f
    }

    #[test]
    fn quads_are_triangulated() {
        let f = write("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
        let m = load(f.path(), false).unwrap();
        assert_eq!(m.len(), 2);
    }

    #[test]
    fn smooth_makes_vertex_normals_and_vn_is_kept() {
        let f = write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        let m = load(f.path(), true).unwrap();
        assert_eq!(m.normals.len(), 3);
        assert!((m.normals[0].length() - 1.0).abs() < 1e-12);
        let f = write(
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1/1 2/2/1 3/3/1\n",
        );
        let m = load(f.path(), false).unwrap();
        assert_eq!(m.normals, vec![DVec3::Z]);
        assert_eq!(m.uvs.len(), 3);
    }

    #[test]
    fn a_bad_line_is_named() {
        let f = write("v 0 0 0\nv 1 0 0\nv 0 1 oops\nf 1 2 3\n");
        let e = load(f.path(), false).unwrap_err();
        assert_eq!(e.line, Some(3), "{e:?}");
        assert!(e.message.contains("vertex position"), "{}", e.message);
    }
}
