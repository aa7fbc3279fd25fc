//! Every diagnostic code Prism reports: one closed set, each with the stable string that reports
//! print and docs/ name. The strings never change once published; add a variant, do not rename one.

use std::fmt;

/// Defines `Code` and its strings from one list, so a variant cannot lack its string.
macro_rules! codes {
    ($($variant:ident = $text:literal,)*) => {
        /// A diagnostic's stable code.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Code {
            $($variant,)*
        }

        impl Code {
            /// Every code, in the table's order.
            pub const ALL: &[Code] = &[$(Code::$variant,)*];

            /// The code as reports print it: `prism::parse::syntax`, ...
            pub const fn as_str(self) -> &'static str {
                match self {
                    $(Code::$variant => $text,)*
                }
            }
        }
    };
}

codes! {
    CompatAreaIllumination = "prism::compat::area_illumination",
    CompatDirectiveWithoutHash = "prism::compat::directive_without_hash",
    CompatDoubleIlluminate = "prism::compat::double_illuminate",
    CompatSpotOrder = "prism::compat::spot_order",
    CompatUnsupportedDeclaration = "prism::compat::unsupported_declaration",

    DirectiveBreakOutside = "prism::directive::break_outside",
    DirectiveErrorDirective = "prism::directive::error_directive",
    DirectiveWarning = "prism::directive::warning",
    DirectiveZeroStep = "prism::directive::zero_step",

    EvalAreaLightSamples = "prism::eval::area_light_samples",
    EvalArrayIndex = "prism::eval::array_index",
    EvalArrayInit = "prism::eval::array_init",
    EvalArraySize = "prism::eval::array_size",
    EvalArrayUnset = "prism::eval::array_unset",
    EvalBrickSize = "prism::eval::brick_size",
    EvalCamera = "prism::eval::camera",
    EvalColourComponents = "prism::eval::colour_components",
    EvalDegenerateShape = "prism::eval::degenerate_shape",
    EvalDegenerateTriangle = "prism::eval::degenerate_triangle",
    EvalDiscNormal = "prism::eval::disc_normal",
    EvalDivisionByZero = "prism::eval::division_by_zero",
    EvalDomain = "prism::eval::domain",
    EvalEmptyCsg = "prism::eval::empty_csg",
    EvalEmptyMesh = "prism::eval::empty_mesh",
    EvalExpectedColour = "prism::eval::expected_colour",
    EvalExpectedFloat = "prism::eval::expected_float",
    EvalExpectedSeed = "prism::eval::expected_seed",
    EvalExpectedString = "prism::eval::expected_string",
    EvalExpectedTransform = "prism::eval::expected_transform",
    EvalExpectedValue = "prism::eval::expected_value",
    EvalExpectedVector = "prism::eval::expected_vector",
    EvalFailedDeclaration = "prism::eval::failed_declaration",
    EvalFunction = "prism::eval::function",
    EvalFunctionArguments = "prism::eval::function_arguments",
    EvalGamma = "prism::eval::gamma",
    EvalFractal = "prism::eval::fractal",
    EvalGradientZero = "prism::eval::gradient_zero",
    EvalNoiseGenerator = "prism::eval::noise_generator",
    EvalIgnored = "prism::eval::ignored",
    EvalIgnoredSetting = "prism::eval::ignored_setting",
    EvalImageFile = "prism::eval::image_file",
    EvalImageFormat = "prism::eval::image_format",
    EvalInconsistentNormals = "prism::eval::inconsistent_normals",
    EvalIor = "prism::eval::ior",
    EvalLightInShape = "prism::eval::light_in_shape",
    EvalMacroArguments = "prism::eval::macro_arguments",
    EvalMapEmpty = "prism::eval::map_empty",
    EvalMapEntry = "prism::eval::map_entry",
    EvalMapTooLong = "prism::eval::map_too_long",
    EvalMapWithBlockPattern = "prism::eval::map_with_block_pattern",
    EvalMapWithoutPattern = "prism::eval::map_without_pattern",
    EvalMatrix = "prism::eval::matrix",
    EvalMember = "prism::eval::member",
    EvalMesh2 = "prism::eval::mesh2",
    EvalMesh2Count = "prism::eval::mesh2_count",
    EvalMesh2Index = "prism::eval::mesh2_index",
    EvalMeshMixed = "prism::eval::mesh_mixed",
    EvalMeshTextures = "prism::eval::mesh_textures",
    EvalNestedObject = "prism::eval::nested_object",
    EvalNonAsciiText = "prism::eval::non_ascii_text",
    EvalNotAMacro = "prism::eval::not_a_macro",
    EvalNotAnArray = "prism::eval::not_an_array",
    EvalOperand = "prism::eval::operand",
    EvalPlaneNormal = "prism::eval::plane_normal",
    EvalReservedName = "prism::eval::reserved_name",
    EvalRoughness = "prism::eval::roughness",
    EvalSecondCamera = "prism::eval::second_camera",
    EvalStrayValue = "prism::eval::stray_value",
    EvalTraceLevel = "prism::eval::trace_level",
    EvalType = "prism::eval::type",
    EvalTypeMismatch = "prism::eval::type_mismatch",
    EvalUndeclared = "prism::eval::undeclared",
    EvalUnexpected = "prism::eval::unexpected",
    EvalUnexpectedKeyword = "prism::eval::unexpected_keyword",
    EvalUnexpectedValue = "prism::eval::unexpected_value",
    EvalUnknownKeyword = "prism::eval::unknown_keyword",
    EvalVectorTooLong = "prism::eval::vector_too_long",
    EvalWarpRepeat = "prism::eval::warp_repeat",
    EvalZeroScale = "prism::eval::zero_scale",

    Internal = "prism::internal",

    IoFont = "prism::io::font",
    IoImage = "prism::io::image",
    IoMode = "prism::io::mode",
    IoNotFound = "prism::io::not_found",
    IoNotOpen = "prism::io::not_open",
    IoObj = "prism::io::obj",
    IoRays = "prism::io::rays",
    IoRead = "prism::io::read",
    IoReadItem = "prism::io::read_item",
    IoReadScene = "prism::io::read_scene",
    IoRefusedPath = "prism::io::refused_path",
    IoWrite = "prism::io::write",

    LimitDepth = "prism::limit::depth",
    LimitFileSize = "prism::limit::file_size",
    LimitIterations = "prism::limit::iterations",
    LimitMesh = "prism::limit::mesh",
    LimitObjects = "prism::limit::objects",
    LimitString = "prism::limit::string",
    LimitTokens = "prism::limit::tokens",

    ParseColourBlock = "prism::parse::colour_block",
    ParseStrayBracket = "prism::parse::stray_bracket",
    ParseStrayPunctuation = "prism::parse::stray_punctuation",
    ParseSyntax = "prism::parse::syntax",
    ParseTooDeep = "prism::parse::too_deep",
    ParseTooLong = "prism::parse::too_long",
    ParseUnknownBlock = "prism::parse::unknown_block",
    ParseUnknownDirective = "prism::parse::unknown_directive",
    ParseVectorTooLong = "prism::parse::vector_too_long",

    RenderThreads = "prism::render::threads",
    RenderTooLarge = "prism::render::too_large",
    RenderUnsupported = "prism::render::unsupported",
    RenderMaxGradient = "prism::render::max_gradient",

    Trace = "prism::trace",

    UnsupportedDirective = "prism::unsupported::directive",
    UnsupportedFeature = "prism::unsupported::feature",
    UnsupportedFunction = "prism::unsupported::function",
    UnsupportedImageFormat = "prism::unsupported::image_format",
    UnsupportedInterpolate = "prism::unsupported::interpolate",
    UnsupportedMapType = "prism::unsupported::map_type",
    UnsupportedPalette = "prism::unsupported::palette",
    UnsupportedPattern = "prism::unsupported::pattern",
}

impl fmt::Display for Code {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl PartialEq<&str> for Code {
    fn eq(&self, other: &&str) -> bool {
        self.as_str() == *other
    }
}

impl PartialEq<Code> for &str {
    fn eq(&self, other: &Code) -> bool {
        *self == other.as_str()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_distinct_and_in_prisms_namespace() {
        let mut seen = std::collections::HashSet::new();
        for code in Code::ALL {
            assert!(code.as_str().starts_with("prism::"), "{code}");
            assert!(seen.insert(code.as_str()), "{code} twice");
        }
    }

    /// Every `prism::...` code the documentation names is one Prism can report.
    #[test]
    fn every_code_the_docs_name_exists() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut pages = vec![root.join("README.md")];
        for entry in std::fs::read_dir(root.join("docs")).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "md") {
                pages.push(path);
            }
        }
        let mut named = 0;
        for page in pages {
            let text = std::fs::read_to_string(&page).unwrap();
            for (at, _) in text.match_indices("prism::") {
                let rest = &text[at..];
                let len = rest
                    .find(|c: char| {
                        !(c.is_ascii_lowercase() || c.is_ascii_digit() || "_:".contains(c))
                    })
                    .unwrap_or(rest.len());
                let word = rest[..len].trim_end_matches(':');
                if word == "prism" {
                    continue;
                }
                named += 1;
                assert!(
                    Code::ALL.iter().any(|c| c.as_str() == word),
                    "{} names `{word}`, which is no code",
                    page.display()
                );
            }
        }
        assert!(named > 0, "the docs name no code: the scan is broken");
    }
}
