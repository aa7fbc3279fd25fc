//! The values the interpreter computes: numbers, vectors, colours, strings, and every kind of
//! scene item a `#declare` can hold. Arithmetic on numbers, vectors and colours follows POV-Ray:
//! a float is promoted to every component, a shorter vector is padded with zeros.

use std::rc::Rc;

use glam::{DVec2, DVec3};

use crate::geometry::transform::Transform;
use crate::lang::ast::MacroDef;
use crate::scene::{Finish, Interior, Light, Object, Pigment, Rgbft, Texture};

use super::build::CameraSpec;
use super::random::RandomStream;

/// Up to five components: uv (2), vectors (3), 4-D vectors (4), colours (5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VecN {
    pub len: u8,
    pub c: [f64; 5],
}

impl VecN {
    pub fn new(values: &[f64]) -> VecN {
        let mut c = [0.0; 5];
        c[..values.len()].copy_from_slice(values);
        VecN {
            len: values.len() as u8,
            c,
        }
    }

    pub fn splat(v: f64, len: u8) -> VecN {
        let mut c = [0.0; 5];
        c[..len as usize].fill(v);
        VecN { len, c }
    }

    pub fn from3(v: DVec3) -> VecN {
        VecN::new(&[v.x, v.y, v.z])
    }

    pub fn vec3(&self) -> DVec3 {
        DVec3::new(self.c[0], self.c[1], self.c[2])
    }

    pub fn vec2(&self) -> DVec2 {
        DVec2::new(self.c[0], self.c[1])
    }

    pub fn values(&self) -> &[f64] {
        &self.c[..self.len as usize]
    }

    pub fn map(self, f: impl Fn(f64) -> f64) -> VecN {
        let mut out = self;
        for v in &mut out.c[..self.len as usize] {
            *v = f(*v);
        }
        out
    }

    pub fn zip(self, o: VecN, f: impl Fn(f64, f64) -> f64) -> VecN {
        let len = self.len.max(o.len);
        let mut c = [0.0; 5];
        for (i, v) in c.iter_mut().enumerate().take(len as usize) {
            *v = f(self.c[i], o.c[i]);
        }
        VecN { len, c }
    }
}

/// A declared array: dimensions, and elements in row-major order (`None` until set).
#[derive(Clone, Debug)]
pub struct Array {
    pub dims: Vec<usize>,
    pub items: Vec<Option<Value>>,
}

#[derive(Clone, Debug)]
pub enum Value {
    Float(f64),
    Vector(VecN),
    /// A colour (from `rgb`, `color`, ...): always five components.
    Colour(Rgbft),
    Str(Rc<str>),
    Pigment(Rc<Pigment>),
    Normal(Rc<crate::scene::normal::Normal>),
    ColourMap(std::sync::Arc<crate::scene::pattern::ColourMap>),
    Finish(Rc<Finish>),
    Interior(Rc<Interior>),
    Texture(Rc<Texture>),
    Object(Rc<Object>),
    Camera(Rc<CameraSpec>),
    Light(Rc<Light>),
    Transform(Rc<Transform>),
    Array(Rc<Array>),
    Macro(Rc<MacroDef>),
    /// A user-defined function: `#declare F = function(a) { a * a }`.
    Function(Rc<super::function::FunctionValue>),
    /// `material { texture { ... } interior { ... } }`: either part may be missing.
    Material(Rc<Material>),
    Sky(Rc<crate::scene::sky::SkySphere>),
    Fog(Rc<crate::scene::fog::Fog>),
    /// A random stream from `seed(n)`. Copies (`#declare Q = R;`, a macro parameter, an array
    /// element) share the state, so `rand(Q)` advances `R` too, as in POV-Ray.
    Seed(Rc<RandomStream>),
    /// What a declaration made of a POV-Ray feature Prism does not support: nothing, until it is
    /// used (an include file declares dozens of textures; a scene uses two).
    Unsupported(Rc<UnsupportedDecl>),
    /// A file opened with `#fopen`.
    File(Rc<super::files::DataFile>),
}

/// A declaration that used unsupported features, or (with none) one that failed with an error.
#[derive(Debug)]
pub struct UnsupportedDecl {
    /// The features, as `Diagnostic::feature` names them; none for a declaration that failed.
    pub features: Vec<String>,
    /// The declared name, where it was declared.
    pub at: crate::diag::Span,
}

impl UnsupportedDecl {
    /// What a name stands for after its declaration failed with an error (reported there), so
    /// that its uses do not each report it again.
    pub fn failed(at: crate::diag::Span) -> Value {
        Value::Unsupported(Rc::new(UnsupportedDecl {
            features: Vec::new(),
            at,
        }))
    }

    pub fn is_failure(&self) -> bool {
        self.features.is_empty()
    }
}

/// A declared material: the texture and interior it gives an object.
#[derive(Clone, Debug, Default)]
pub struct Material {
    pub texture: Option<Texture>,
    pub interior: Option<Interior>,
}

impl Value {
    /// What a report calls this kind of value: "expected a pigment, found a float".
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Float(_) => "a float",
            Value::Vector(v) if v.len == 2 => "a 2-D vector",
            Value::Vector(v) if v.len == 4 => "a 4-D vector",
            Value::Vector(v) if v.len == 5 => "a 5-D vector",
            Value::Vector(_) => "a vector",
            Value::Colour(_) => "a colour",
            Value::Str(_) => "a string",
            Value::Pigment(_) => "a pigment",
            Value::Normal(_) => "a normal",
            Value::ColourMap(_) => "a color_map",
            Value::Finish(_) => "a finish",
            Value::Interior(_) => "an interior",
            Value::Texture(_) => "a texture",
            Value::Object(_) => "an object",
            Value::Camera(_) => "a camera",
            Value::Light(_) => "a light source",
            Value::Transform(_) => "a transform",
            Value::Array(_) => "an array",
            Value::Macro(_) => "a macro",
            Value::Function(_) => "a function",
            Value::Seed(_) => "a random stream",
            Value::Material(_) => "a material",
            Value::Sky(_) => "a sky_sphere",
            Value::Fog(_) => "a fog",
            Value::Unsupported(_) => "a declaration Prism could not make",
            Value::File(_) => "a file",
        }
    }

    /// Numbers, vectors and colours as components (floats as one).
    pub fn as_numeric(&self) -> Option<VecN> {
        match self {
            Value::Float(f) => Some(VecN::new(&[*f])),
            Value::Vector(v) => Some(*v),
            Value::Colour(c) => Some(VecN::new(&c.to_array())),
            _ => None,
        }
    }

    pub fn is_numeric(&self) -> bool {
        matches!(self, Value::Float(_) | Value::Vector(_) | Value::Colour(_))
    }
}

/// POV-Ray's truth: a float is true when its magnitude exceeds 1e-10.
pub fn truthy(f: f64) -> bool {
    f.abs() > 1e-10
}
