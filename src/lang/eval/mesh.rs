//! `mesh { ... }`, `mesh2 { ... }` and Prism's `mesh { obj "file.obj" [smooth] }`: lists of
//! triangles (with their normals, uvs and textures) to a shared `Mesh` with its BVH.

use std::rc::Rc;
use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::build::describe;
use super::expr::type_error;
use super::value::Value;
use super::{EResult, Evaluator, Resolved};
use crate::diag::{Code, Diagnostic};
use crate::diag::{SourceRef, Span};
use crate::geometry::Shape;
use crate::geometry::mesh::{Mesh, MeshTriangle, NONE, TriAttr};
use crate::lang::ast::{Block, Element};
use crate::scene::{Geometry, Object, Texture};

/// The most vertices, normals, uvs or faces one mesh may list.
const MAX_ITEMS: usize = 50_000_000;

/// A face: vertex indices, texture slots of its corners, where it is written.
type Face = ([u32; 3], [u16; 3], Span);
/// Normal or uv indices of a face, and where they are written.
type Indices = ([u32; 3], Span);

/// One item of a mesh2 list: an expression, or a vector of a run of plain numbers.
#[derive(Clone, Copy)]
enum Item<'a> {
    Expr(&'a crate::lang::ast::Expr),
    Literal(crate::lang::ast::LiteralVector, Span),
}

impl Item<'_> {
    fn span(&self) -> Span {
        match self {
            Item::Expr(e) => e.span(),
            Item::Literal(_, s) => *s,
        }
    }
}

fn too_many(name: &str, count: usize, span: Span) -> Diagnostic {
    Diagnostic::error(
        Code::EvalMesh2Count,
        format!("`{name}` says {count} items but lists more"),
    )
    .at(span, "one too many")
    .help("make the count at the start match the items")
}

/// The textures a mesh's triangles name, as slots 1, 2, ...
#[derive(Default)]
struct Slots {
    textures: Vec<Arc<Texture>>,
}

impl Slots {
    /// The slot of a texture; consecutive triangles usually share one.
    fn slot(&mut self, t: Texture) -> EResult<u16> {
        if let Some(i) = self.textures.iter().rposition(|x| **x == t) {
            return Ok(i as u16 + 1);
        }
        if self.textures.len() >= u16::MAX as usize - 1 {
            return Err(Diagnostic::error(
                Code::EvalMeshTextures,
                "a mesh may use at most 65534 textures",
            ));
        }
        self.textures.push(Arc::new(t));
        Ok(self.textures.len() as u16)
    }
}

impl Evaluator<'_> {
    /// `mesh { ... }`: triangles and smooth triangles, or an OBJ file, then object modifiers.
    pub(super) fn mesh_block(&mut self, b: &Block) -> EResult<Object> {
        let src = SourceRef(b.span);
        self.in_block(b, |ev| {
            let mut tris: Vec<MeshTriangle> = Vec::new();
            let mut normals: Vec<DVec3> = Vec::new();
            let mut uvs: Vec<DVec2> = Vec::new();
            let mut slots = Slots::default();
            let mut inside_vector = None;
            let mut from_obj: Option<(Mesh, Span)> = None;
            // The geometry first; the object modifiers after it are read once the mesh is
            // built.
            while let Some(el) = ev.peek()? {
                match &el {
                    Element::Block(t) if matches!(t.keyword.name, "triangle" | "smooth_triangle") => {
                        ev.advance();
                        let tri = ev.mesh_triangle(t, &mut normals, &mut uvs, &mut slots)?;
                        tris.push(tri);
                        if tris.len() > MAX_ITEMS {
                            return Err(Diagnostic::error(Code::LimitMesh, "this mesh has too many triangles")
                                .at(t.span, "one too many")
                                .help(format!("a mesh holds at most {MAX_ITEMS} triangles")));
                        }
                    }
                    Element::Keyword(k) if k.name == "inside_vector" => {
                        ev.advance();
                        inside_vector = Some(ev.mesh_vector("the inside vector")?);
                    }
                    Element::Keyword(k) if k.name == "hierarchy" => {
                        // POV-Ray's switch for its own mesh tree; Prism always builds one.
                        ev.advance();
                        if let Some(Element::Expr(_)) = ev.peek()? {
                            ev.advance();
                        }
                    }
                    Element::Keyword(k) if k.name == "obj" => {
                        ev.advance();
                        let e = ev.mesh_expr("the OBJ file's name", "\"bunny.obj\"")?;
                        let name = ev.string(&e, "the OBJ file's name")?;
                        let smooth = if let Some(Element::Keyword(s)) = ev.peek()?
                            && s.name == "smooth"
                        {
                            ev.advance();
                            true
                        } else {
                            false
                        };
                        let span = e.span();
                        let path = match ev.resolve_file(&name, span)? {
                            Resolved::File(p) => p,
                            Resolved::Library(_) => {
                                return Err(Diagnostic::error(Code::IoObj, format!("cannot find `{name}`"))
                                    .at(span, "this file")
                                    .help("OBJ files are read from the scene's folder and the include paths"));
                            }
                        };
                        let mesh = crate::obj::load(&path, smooth).map_err(|e| {
                            let at = e.line.map_or(String::new(), |l| format!(" line {l}"));
                            Diagnostic::error(
                                Code::IoObj,
                                format!("cannot read `{name}`{at}: {}", e.message),
                            )
                            .at(span, "this OBJ file")
                            .help(format!(
                                "the file read was {}; OBJ files need v and f lines (vn and vt are used when present)",
                                path.display()
                            ))
                        })?;
                        from_obj = Some((mesh, span));
                    }
                    _ => break,
                }
            }
            let mesh = match from_obj {
                Some((mut mesh, span)) => {
                    if !tris.is_empty() {
                        return Err(Diagnostic::error(
                            Code::EvalMeshMixed,
                            "a mesh reads either an OBJ file or triangles, not both",
                        )
                        .at(span, "the OBJ file")
                        .help("put the extra triangles in a second mesh and join them with union"));
                    }
                    if let Some(v) = inside_vector {
                        mesh.inside_vector = (v.length_squared() > 0.0).then(|| v.normalize());
                    }
                    mesh
                }
                None => {
                    if tris.is_empty() {
                        return Err(Diagnostic::error(Code::EvalEmptyMesh, "a mesh needs triangles")
                            .at(b.keyword.span, "empty")
                            .help("list `triangle { a, b, c }` blocks, or read a file with `obj \"file.obj\"`"));
                    }
                    Mesh::new(tris, normals, uvs, inside_vector)
                }
            };
            ev.finish_mesh(mesh, slots, src, "mesh")
        })
    }

    /// The elements after the geometry are the object's modifiers.
    fn finish_mesh(
        &mut self,
        mesh: Mesh,
        slots: Slots,
        src: SourceRef,
        block: &str,
    ) -> EResult<Object> {
        let mut obj = Object::new(Geometry::Shape(Shape::Mesh(Arc::new(mesh))), src);
        obj.mesh_textures = slots.textures;
        self.object_modifiers(&mut obj, block)?;
        Ok(obj)
    }

    fn mesh_expr(&mut self, what: &str, example: &str) -> EResult<Rc<crate::lang::ast::Expr>> {
        match self.next()? {
            Some(Element::Expr(e)) => Ok(e),
            Some(other) => Err(Diagnostic::error(
                Code::EvalExpectedValue,
                format!("expected {what}"),
            )
            .at(other.span(), format!("{what} is expected here"))
            .help(format!("write {what} like {example}"))),
            None => Err(Diagnostic::error(
                Code::EvalExpectedValue,
                format!("expected {what}, found the end of the block"),
            )
            .at(self.end_span(), format!("{what} is missing"))
            .help(format!("write {what} like {example}"))),
        }
    }

    fn mesh_vector(&mut self, what: &str) -> EResult<DVec3> {
        let e = self.mesh_expr(what, "<1, 2, 3>")?;
        self.vector(&e, what)
    }

    /// `triangle { a, b, c [uv_vectors ua, ub, uc] [texture { .. }] }` and
    /// `smooth_triangle { a, na, b, nb, c, nc ... }` inside a mesh.
    fn mesh_triangle(
        &mut self,
        t: &Block,
        normals: &mut Vec<DVec3>,
        uvs: &mut Vec<DVec2>,
        slots: &mut Slots,
    ) -> EResult<MeshTriangle> {
        let smooth = t.keyword.name == "smooth_triangle";
        self.in_block(t, |ev| {
            let mut corners = [DVec3::ZERO; 3];
            let mut ns = [DVec3::ZERO; 3];
            for i in 0..3 {
                if i > 0 {
                    ev.skip_comma()?;
                }
                corners[i] = ev.mesh_vector("a corner")?;
                if smooth {
                    ev.skip_comma()?;
                    ns[i] = ev.mesh_vector("the corner's normal")?;
                }
            }
            let mut attr = TriAttr {
                normals: [NONE; 3],
                uvs: [NONE; 3],
                texture: 0,
            };
            if smooth {
                let base = normals.len() as u32;
                normals.extend(ns.iter().map(|n| n.normalize_or(DVec3::X)));
                attr.normals = [base, base + 1, base + 2];
            }
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Keyword(k) if k.name == "uv_vectors" => {
                        let base = uvs.len() as u32;
                        for i in 0..3 {
                            if i > 0 {
                                ev.skip_comma()?;
                            }
                            let e = ev.mesh_expr("a uv vector", "<0.5, 0.5>")?;
                            let v = ev.eval(&e)?;
                            let uv = match v {
                                Value::Vector(v) => v.vec2(),
                                Value::Float(f) => DVec2::splat(f),
                                other => return Err(type_error("a uv vector", &other, e.span())),
                            };
                            uvs.push(uv);
                        }
                        attr.uvs = [base, base + 1, base + 2];
                    }
                    Element::Block(tb) if tb.keyword.name == "texture" => {
                        let tex = ev.texture_block(tb, None)?;
                        attr.texture =
                            slots.slot(tex).map_err(|d| d.at(tb.span, "this texture"))?;
                    }
                    Element::Comma(_) => {}
                    _ => {
                        return Err(ev.unexpected_in_mesh(
                            &el,
                            t.keyword.name,
                            &["uv_vectors", "texture"],
                        ));
                    }
                }
            }
            Ok(MeshTriangle { corners, attr })
        })
    }

    fn unexpected_in_mesh(&self, el: &Element, block: &str, valid: &[&str]) -> Diagnostic {
        let d = Diagnostic::error(
            Code::EvalUnexpected,
            format!("unexpected {} in a mesh's `{block}`", describe(el)),
        )
        .at(el.span(), "not expected here");
        d.help(format!(
            "a mesh's {block} takes its corners, then {}",
            valid.join(", ")
        ))
    }

    /// `mesh2 { vertex_vectors {..} normal_vectors {..} uv_vectors {..} texture_list {..}
    /// face_indices {..} normal_indices {..} uv_indices {..} inside_vector <..> ... }`.
    pub(super) fn mesh2_block(&mut self, b: &Block) -> EResult<Object> {
        let src = SourceRef(b.span);
        self.in_block(b, |ev| {
            let mut vertices: Option<(Vec<DVec3>, Span)> = None;
            let mut normals: Option<(Vec<DVec3>, Span)> = None;
            let mut uvs: Option<(Vec<DVec2>, Span)> = None;
            let mut textures: Vec<Arc<Texture>> = Vec::new();
            let mut faces: Option<(Vec<Face>, Span)> = None;
            let mut normal_idx: Option<(Vec<Indices>, Span)> = None;
            let mut uv_idx: Option<(Vec<Indices>, Span)> = None;
            let mut inside_vector = None;
            // The lists first; the object modifiers after them are read once the mesh is built.
            while let Some(el) = ev.peek()? {
                match &el {
                    Element::Block(bb)
                        if !matches!(
                            bb.keyword.name,
                            "vertex_vectors"
                                | "normal_vectors"
                                | "uv_vectors"
                                | "texture_list"
                                | "face_indices"
                                | "normal_indices"
                                | "uv_indices"
                        ) =>
                    {
                        break;
                    }
                    Element::Keyword(k) if k.name != "inside_vector" => break,
                    Element::Block(_) | Element::Keyword(_) => ev.advance(),
                    _ => break,
                }
                match &el {
                    Element::Block(bb) => match bb.keyword.name {
                        "vertex_vectors" => vertices = Some((ev.vector_list(bb)?, bb.span)),
                        "normal_vectors" => normals = Some((ev.vector_list(bb)?, bb.span)),
                        "uv_vectors" => {
                            let list = ev.list(bb, |ev, item| match item {
                                Item::Literal(v, _) => Ok(DVec2::new(v.values[0], v.values[1])),
                                Item::Expr(e) => match ev.eval(e)? {
                                    Value::Vector(v) => Ok(v.vec2()),
                                    Value::Float(f) => Ok(DVec2::splat(f)),
                                    other => Err(type_error("a uv vector", &other, e.span())),
                                },
                            })?;
                            uvs = Some((list, bb.span));
                        }
                        "texture_list" => textures = ev.texture_list(bb)?,
                        "face_indices" => {
                            faces = Some((ev.face_list(bb, !textures.is_empty())?, bb.span))
                        }
                        "normal_indices" => normal_idx = Some((ev.index_list(bb)?, bb.span)),
                        "uv_indices" => uv_idx = Some((ev.index_list(bb)?, bb.span)),
                        _ => unreachable!("checked above"),
                    },
                    _ => inside_vector = Some(ev.mesh_vector("the inside vector")?),
                }
            }
            let Some((vertices, _)) = vertices else {
                return Err(
                    Diagnostic::error(Code::EvalMesh2, "a mesh2 needs its vertex_vectors")
                        .at(b.keyword.span, "no vertices")
                        .help("list them first: vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }"),
                );
            };
            let Some((faces, faces_span)) = faces else {
                return Err(Diagnostic::error(
                    Code::EvalMesh2,
                    "a mesh2 needs its face_indices",
                )
                .at(b.keyword.span, "no faces")
                .help(
                    "face_indices { 1, <0, 1, 2> } makes one triangle of the first three vertices",
                ));
            };
            let normals_list = normals.as_ref().map(|(n, _)| n.clone()).unwrap_or_default();
            let uv_list = uvs.as_ref().map(|(u, _)| u.clone()).unwrap_or_default();
            // POV-Ray: without normal_indices the face indices serve, if there is a normal per
            // vertex; likewise uv_indices.
            let normal_of = |i: usize| -> EResult<Option<[u32; 3]>> {
                match (&normal_idx, &normals) {
                    (Some((list, _)), _) => Ok(list.get(i).map(|(n, _)| *n)),
                    (None, Some((n, span))) if n.len() == vertices.len() => Ok(Some(faces[i].0)),
                    (None, Some((_, span))) => Err(Diagnostic::error(
                        Code::EvalMesh2,
                        "normal_vectors without normal_indices need one normal per vertex",
                    )
                    .at(*span, "a different count from vertex_vectors")
                    .help("add normal_indices, or give exactly as many normals as vertices")),
                    (None, None) => Ok(None),
                }
            };
            let uv_of = |i: usize| -> EResult<Option<[u32; 3]>> {
                match (&uv_idx, &uvs) {
                    (Some((list, _)), _) => Ok(list.get(i).map(|(n, _)| *n)),
                    (None, Some((u, _))) if u.len() == vertices.len() => Ok(Some(faces[i].0)),
                    (None, Some((u, _))) if u.len() == 1 => Ok(Some([0, 0, 0])),
                    (None, Some((_, span))) => Err(Diagnostic::error(
                        Code::EvalMesh2,
                        "uv_vectors without uv_indices need one uv per vertex",
                    )
                    .at(*span, "a different count from vertex_vectors")
                    .help("add uv_indices, or give exactly as many uv vectors as vertices")),
                    (None, None) => Ok(None),
                }
            };
            let mut tris = Vec::with_capacity(faces.len());
            for (i, (f, tex, span)) in faces.iter().enumerate() {
                for &k in f {
                    if k as usize >= vertices.len() {
                        return Err(Diagnostic::error(
                            Code::EvalMesh2Index,
                            format!("vertex index {k} is beyond the {} vertices", vertices.len()),
                        )
                        .at(*span, "this face")
                        .help("indices count from 0"));
                    }
                }
                let ni = normal_of(i)?;
                if let Some(ni) = ni {
                    for &k in &ni {
                        if k as usize >= normals_list.len() {
                            let at = normal_idx
                                .as_ref()
                                .and_then(|(l, _)| l.get(i).map(|x| x.1))
                                .unwrap_or(*span);
                            return Err(Diagnostic::error(
                                Code::EvalMesh2Index,
                                format!(
                                    "normal index {k} is beyond the {} normals",
                                    normals_list.len()
                                ),
                            )
                            .at(at, "this face's normals")
                            .help("indices count from 0"));
                        }
                    }
                }
                let ui = uv_of(i)?;
                if let Some(ui) = ui {
                    for &k in &ui {
                        if k as usize >= uv_list.len() {
                            return Err(Diagnostic::error(
                                Code::EvalMesh2Index,
                                format!("uv index {k} is beyond the {} uv vectors", uv_list.len()),
                            )
                            .at(*span, "this face")
                            .help("indices count from 0"));
                        }
                    }
                }
                if tex[0] as usize > textures.len() {
                    return Err(Diagnostic::error(
                        Code::EvalMesh2Index,
                        format!(
                            "texture index {} is beyond the texture_list",
                            tex[0] as usize - 1
                        ),
                    )
                    .at(*span, "this face")
                    .help("texture indices count from 0 in the texture_list"));
                }
                tris.push(MeshTriangle {
                    corners: f.map(|k| vertices[k as usize]),
                    attr: TriAttr {
                        normals: ni.unwrap_or([NONE; 3]),
                        uvs: ui.unwrap_or([NONE; 3]),
                        texture: tex[0],
                    },
                });
            }
            if tris.is_empty() {
                return Err(
                    Diagnostic::error(Code::EvalEmptyMesh, "a mesh2 needs faces")
                        .at(faces_span, "no faces"),
                );
            }
            let normals_list = normals_list
                .into_iter()
                .map(|n| n.normalize_or(DVec3::X))
                .collect();
            let mesh = Mesh::new(tris, normals_list, uv_list, inside_vector);
            let slots = Slots { textures };
            ev.finish_mesh(mesh, slots, src, "mesh2")
        })
    }

    /// `{ count, item, item, ... }` with optional commas; the count must match.
    fn list<T>(
        &mut self,
        b: &Block,
        mut item: impl FnMut(&mut Self, Item<'_>) -> EResult<T>,
    ) -> EResult<Vec<T>> {
        let name = b.keyword.name;
        self.in_block(b, |ev| {
            let count_e = ev.mesh_expr(&format!("the number of {name}"), "3")?;
            let count = ev.float(&count_e, "the count")?;
            if !(count >= 0.0 && count <= MAX_ITEMS as f64) {
                return Err(Diagnostic::error(
                    Code::EvalMesh2Count,
                    format!("`{name}` cannot hold {count} items"),
                )
                .at(count_e.span(), "this count")
                .help(format!("a list holds 0 to {MAX_ITEMS} items")));
            }
            let count = count as usize;
            // Never trust a count for the allocation: grow as items come.
            let mut out = Vec::with_capacity(count.min(1 << 20));
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Comma(_) => {}
                    Element::Expr(e) => {
                        if out.len() == count {
                            return Err(too_many(name, count, e.span()));
                        }
                        out.push(item(ev, Item::Expr(e))?);
                    }
                    Element::Numbers(run) => {
                        for (v, span) in run.vectors.iter().zip(&run.spans) {
                            if out.len() == count {
                                return Err(too_many(name, count, *span));
                            }
                            out.push(item(ev, Item::Literal(*v, *span))?);
                        }
                    }
                    other => {
                        return Err(Diagnostic::error(
                            Code::EvalUnexpected,
                            format!("unexpected {} in `{name}`", describe(other)),
                        )
                        .at(other.span(), "not an item")
                        .help(format!(
                            "`{name}` holds its count, then the items separated by commas"
                        )));
                    }
                }
            }
            if out.len() != count {
                return Err(Diagnostic::error(
                    Code::EvalMesh2Count,
                    format!("`{name}` says {count} items but lists {}", out.len()),
                )
                .at(count_e.span(), "this count")
                .help("make the count at the start match the items"));
            }
            Ok(out)
        })
    }

    fn vector_list(&mut self, b: &Block) -> EResult<Vec<DVec3>> {
        self.list(b, |ev, item| ev.item_vector(item))
    }

    fn item_vector(&mut self, item: Item<'_>) -> EResult<DVec3> {
        match item {
            Item::Expr(e) => self.vector(e, "a vector"),
            Item::Literal(v, span) => {
                if v.len > 3 {
                    return Err(Diagnostic::error(
                        Code::EvalExpectedVector,
                        format!("expected a 3-D vector, found a {}-D vector", v.len),
                    )
                    .at(span, "too many components")
                    .help("vertices and normals are <x, y, z>"));
                }
                Ok(DVec3::new(v.values[0], v.values[1], v.values[2]))
            }
        }
    }

    fn index_triple(&mut self, item: Item<'_>) -> EResult<[u32; 3]> {
        let span = item.span();
        let v = self.item_vector(item)?;
        let ok = |x: f64| x >= 0.0 && x < u32::MAX as f64 && x.fract() == 0.0;
        if !(ok(v.x) && ok(v.y) && ok(v.z)) {
            return Err(Diagnostic::error(
                Code::EvalMesh2Index,
                "indices are whole numbers from 0",
            )
            .at(span, "not three indices")
            .help("write <0, 1, 2>"));
        }
        Ok([v.x as u32, v.y as u32, v.z as u32])
    }

    fn index_list(&mut self, b: &Block) -> EResult<Vec<Indices>> {
        self.list(b, |ev, item| {
            let span = item.span();
            Ok((ev.index_triple(item)?, span))
        })
    }

    /// Face indices, each possibly followed by one or three texture indices when the mesh has
    /// a texture_list.
    fn face_list(&mut self, b: &Block, with_textures: bool) -> EResult<Vec<Face>> {
        if !with_textures {
            return self.list(b, |ev, item| {
                let span = item.span();
                Ok((ev.index_triple(item)?, [0; 3], span))
            });
        }
        // With textures the items are not all vectors: read them by hand.
        let name = b.keyword.name;
        self.in_block(b, |ev| {
            let count_e = ev.mesh_expr("the number of faces", "3")?;
            let count = ev.float(&count_e, "the count")?.max(0.0) as usize;
            let mut out: Vec<Face> = Vec::with_capacity(count.min(1 << 20));
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Comma(_) => {}
                    Element::Expr(e) => match ev.eval(e)? {
                        Value::Float(f) => {
                            let Some(last) = out.last_mut() else {
                                return Err(Diagnostic::error(
                                    Code::EvalMesh2,
                                    "a texture index before any face",
                                )
                                .at(e.span(), "here")
                                .help("write <a, b, c>, t"));
                            };
                            let slot = (f.max(0.0) as u16).saturating_add(1);
                            if last.1[0] == 0 {
                                last.1 = [slot; 3];
                            }
                        }
                        _ => out.push((ev.index_triple(Item::Expr(e))?, [0; 3], e.span())),
                    },
                    Element::Numbers(run) => {
                        for (v, span) in run.vectors.iter().zip(&run.spans) {
                            out.push((ev.index_triple(Item::Literal(*v, *span))?, [0; 3], *span));
                        }
                    }
                    other => {
                        return Err(Diagnostic::error(
                            Code::EvalUnexpected,
                            format!("unexpected {} in `{name}`", describe(other)),
                        )
                        .at(other.span(), "not a face")
                        .help("face_indices holds its count, then <a, b, c> faces"));
                    }
                }
            }
            if out.len() != count {
                return Err(Diagnostic::error(
                    Code::EvalMesh2Count,
                    format!("`{name}` says {count} faces but lists {}", out.len()),
                )
                .at(count_e.span(), "this count")
                .help("make the count at the start match the faces"));
            }
            Ok(out)
        })
    }

    fn texture_list(&mut self, b: &Block) -> EResult<Vec<Arc<Texture>>> {
        self.in_block(b, |ev| {
            let count_e = ev.mesh_expr("the number of textures", "2")?;
            let count = ev.float(&count_e, "the count")?.max(0.0) as usize;
            let mut out = Vec::new();
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Comma(_) => {}
                    Element::Block(tb) if tb.keyword.name == "texture" => {
                        out.push(Arc::new(ev.texture_block(tb, None)?));
                    }
                    other => {
                        return Err(Diagnostic::error(
                            Code::EvalUnexpected,
                            format!("unexpected {} in `texture_list`", describe(other)),
                        )
                        .at(other.span(), "not a texture")
                        .help("texture_list { 2, texture { T1 }, texture { T2 } }"));
                    }
                }
            }
            if out.len() != count {
                return Err(Diagnostic::error(
                    Code::EvalMesh2Count,
                    format!(
                        "`texture_list` says {count} textures but lists {}",
                        out.len()
                    ),
                )
                .at(count_e.span(), "this count"));
            }
            Ok(out)
        })
    }
}
