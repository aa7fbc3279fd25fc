//! The interpreter, observed through `#debug`: every operator, function and directive against
//! the value POV-Ray gives.

mod common;

use common::*;

/// The text a scene writes with `#debug`.
fn debug(text: &str) -> String {
    match load_text(text, &root()) {
        Ok(l) => l.debug_output,
        Err(f) => {
            let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
            panic!("scene did not load:\n{text}\n{}", msgs.join("\n"))
        }
    }
}

/// The value of a float expression, to 6 decimals.
fn float(expr: &str) -> String {
    debug(&format!("#declare V = {expr};\n#debug str(V, 0, 6)"))
}

/// The value of a vector expression, as "x y z" to 4 decimals.
fn vector(expr: &str) -> String {
    debug(&format!(
        "#declare V = {expr};\n#debug vstr(3, V, \" \", 0, 4)"
    ))
}

fn error_code(text: &str) -> &'static str {
    match load_text(text, &root()) {
        Ok(_) => panic!("scene loaded but should not:\n{text}"),
        Err(f) => f.diagnostics[0].code.as_str(),
    }
}

#[test]
fn arithmetic_and_precedence() {
    assert_eq!(float("1 + 2 * 3"), "7.000000");
    assert_eq!(float("(1 + 2) * 3"), "9.000000");
    assert_eq!(float("10 - 4 - 3"), "3.000000");
    assert_eq!(float("12 / 3 / 2"), "2.000000");
    assert_eq!(float("-2 * 3"), "-6.000000");
    assert_eq!(float("- -2"), "2.000000");
    assert_eq!(float("+4"), "4.000000");
    assert_eq!(float("2 ^ 10"), "1024.000000");
}

#[test]
fn comparisons_and_logic_inside_parentheses() {
    assert_eq!(float("(1 < 2)"), "1.000000");
    assert_eq!(float("(2 < 1)"), "0.000000");
    assert_eq!(float("(2 <= 2)"), "1.000000");
    assert_eq!(float("(3 > 2)"), "1.000000");
    assert_eq!(float("(2 >= 3)"), "0.000000");
    assert_eq!(float("(1 = 1)"), "1.000000");
    assert_eq!(float("(1 != 1)"), "0.000000");
    // POV-Ray compares with a tolerance of 1e-10.
    assert_eq!(float("(1 = 1 + 1e-11)"), "1.000000");
    assert_eq!(float("(1 & 0)"), "0.000000");
    assert_eq!(float("(1 | 0)"), "1.000000");
    // & and | share one precedence, left to right.
    assert_eq!(float("(1 | 0 & 0)"), "0.000000");
    assert_eq!(float("(!0)"), "1.000000");
    assert_eq!(float("(!3)"), "0.000000");
    assert_eq!(float("(1 ? 5 : 6)"), "5.000000");
    assert_eq!(float("(0 ? 5 : 6)"), "6.000000");
    assert_eq!(float("(1 < 2 ? 3 < 4 ? 7 : 8 : 9)"), "7.000000");
}

#[test]
fn vectors_promote_floats_and_take_components() {
    assert_eq!(vector("<1, 2, 3> + 1"), "2.0000 3.0000 4.0000");
    assert_eq!(vector("2 * <1, 2, 3>"), "2.0000 4.0000 6.0000");
    assert_eq!(vector("<1, 2, 3> * <2, 2, 0.5>"), "2.0000 4.0000 1.5000");
    assert_eq!(vector("x + y * 2 - z"), "1.0000 2.0000 -1.0000");
    // Negating a zero gives -0, which prints as POV-Ray prints it.
    assert_eq!(vector("-x"), "-1.0000 -0.0000 -0.0000");
    assert_eq!(vector("<1 2 3>"), "1.0000 2.0000 3.0000");
    // A missing comma before a minus subtracts, as in POV-Ray.
    assert_eq!(vector("<1 -2 3>"), "-1.0000 3.0000 0.0000");
    assert_eq!(float("<4, 5, 6>.y"), "5.000000");
    assert_eq!(float("<4, 5, 6>.z"), "6.000000");
    assert_eq!(float("<4, 5>.u + <4, 5>.v"), "9.000000");
    assert_eq!(float("(rgb <0.2, 0.4, 0.6>).green"), "0.400000");
    assert_eq!(float("(rgbft <0, 0, 0, 0.3, 0.7>).filter"), "0.300000");
    assert_eq!(float("(rgbft <0, 0, 0, 0.3, 0.7>).transmit"), "0.700000");
    assert_eq!(float("(rgb <1, 1, 1>).gray"), "1.000000");
    assert_eq!(float("(t).t"), "1.000000");
}

#[test]
fn colours_and_their_modifiers() {
    let c = |e: &str| {
        debug(&format!(
            "#declare C = {e};\n#debug vstr(5, C, \" \", 0, 2)"
        ))
    };
    assert_eq!(c("rgb <1, 0.5, 0>"), "1.00 0.50 0.00 0.00 0.00");
    assert_eq!(c("rgb 0.5"), "0.50 0.50 0.50 0.00 0.00");
    assert_eq!(c("rgbf <1, 1, 1, 0.9>"), "1.00 1.00 1.00 0.90 0.00");
    assert_eq!(c("rgbt <1, 1, 1, 0.9>"), "1.00 1.00 1.00 0.00 0.90");
    assert_eq!(c("rgbft <1, 1, 1, 0.2, 0.3>"), "1.00 1.00 1.00 0.20 0.30");
    assert_eq!(c("color red 1 green 0.5"), "1.00 0.50 0.00 0.00 0.00");
    assert_eq!(c("color rgb <1, 0, 0> green 1"), "1.00 1.00 0.00 0.00 0.00");
    assert_eq!(
        c("color rgb 1 filter 0.5 transmit 0.25"),
        "1.00 1.00 1.00 0.50 0.25"
    );
    // A bare float after `color` fills all five channels, as POV-Ray does.
    assert_eq!(c("color 0.5"), "0.50 0.50 0.50 0.50 0.50");
    assert_eq!(
        c("rgb <1, 0, 0> * 0.5 + rgb 0.25"),
        "0.75 0.25 0.25 0.00 0.00"
    );
    assert_eq!(c("srgb 1"), "1.00 1.00 1.00 0.00 0.00");
    assert_eq!(
        debug("#declare C = srgb 0.5;\n#debug str(C.red, 0, 4)"),
        "0.2140"
    );
}

#[test]
fn a_pigment_takes_a_colour_without_its_keyword() {
    // POV-Ray's colour keyword group: `pigment { red 0.75 green 0.5 }` and a colour's name
    // followed by the components it changes (`White filter 0.25`), as POV-Ray 3.7's sample
    // scenes write them (interior/ballbox1.pov, advanced/drums2/drums.inc).
    let img = |pigment: &str| {
        render_text(
            &format!(
                "camera {{ location <0, 0, -3> look_at 0 }}\n\
                 #declare White = rgb 1;\n\
                 sphere {{ 0, 1 pigment {{ {pigment} }} finish {{ ambient 1 diffuse 0 }} }}"
            ),
            16,
            16,
        )
    };
    assert_eq!(
        img("red 0.75 green 0.5 blue 0.25"),
        img("rgb <0.75, 0.5, 0.25>")
    );
    assert_eq!(img("White transmit 0.5"), img("rgbt <1, 1, 1, 0.5>"));
    assert_ne!(img("White transmit 0.5"), img("White"));
}

#[test]
fn povray_2_directives_without_their_hash() {
    // POV-Ray 3.7 reads `declare`, `default` and `include` without `#`, and warns.
    let l = load_text(
        "declare A = 2;\ndefault { finish { ambient 0.3 } }\n#debug str(A, 0, 0)",
        &root(),
    )
    .unwrap_or_else(|_| panic!("the scene loads"));
    assert_eq!(l.debug_output, "2");
    let codes: Vec<_> = l.warnings.iter().map(|w| w.code).collect();
    assert_eq!(
        codes,
        [
            "prism::compat::directive_without_hash",
            "prism::compat::directive_without_hash"
        ]
    );
    // Not `local`, `if` or the others, which POV-Ray 3.7 refuses without `#` too.
    assert!(load_text("local A = 2;", &root()).is_err());
}

#[test]
fn a_hash_before_a_word_that_is_no_directive_is_nothing() {
    // As POV-Ray 3.7 reads them (language/image_size.pov ends a line with `#`).
    let l = load_text(
        "#declare S = sphere { 0, 1 }\n\
         object { #S translate x }\n\
         sphere { 0, 1 # pigment { rgb 1 } }\n\
         camera { location <0, 0, -3> look_at <0, 0, 0>#\n}\n\
         #\ndebug \"line break\"",
        &root(),
    )
    .unwrap_or_else(|f| panic!("{:?}", f.diagnostics));
    assert_eq!(l.scene.objects.len(), 2);
    assert_eq!(l.debug_output, "line break");
    assert_eq!(
        error_code("#delcare A = 1;"),
        "prism::parse::unknown_directive"
    );
}

#[test]
fn what_povray_allows_in_passing() {
    // A comma before a vector's `>` (animations/float4/float4.pov).
    assert_eq!(vector("<1, 2, 3,>"), "1.0000 2.0000 3.0000");
    // A light's colour as a float (textures/patterns/fractals1.pov), `charset utf8`.
    let l = load_text(
        "light_source { <10, 50, -30>, 0.5 }\nglobal_settings { charset utf8 mm_per_unit 40 }",
        &root(),
    )
    .unwrap_or_else(|f| panic!("{:?}", f.diagnostics));
    assert_eq!(l.scene.lights[0].colour, glam::DVec3::splat(0.5));
}

#[test]
fn a_union_of_light_sources_only() {
    // POV-Ray lets a union hold only lights, to move them together (interior/iortest.pov).
    let l = load_text(
        "union { light_source { <0, 1, 0> rgb 1 } light_source { <0, 2, 0> rgb 1 } translate x }",
        &root(),
    )
    .unwrap_or_else(|_| panic!("the scene loads"));
    assert_eq!(l.scene.lights.len(), 2);
    assert!(load_text("union { }", &root()).is_err());
}

#[test]
fn constants() {
    assert_eq!(float("pi"), "3.141593");
    assert_eq!(float("true + yes + on"), "3.000000");
    assert_eq!(float("false + no + off"), "0.000000");
    assert_eq!(vector("x + y + z"), "1.0000 1.0000 1.0000");
    assert_eq!(float("clock"), "0.000000");
    assert_eq!(float("image_width"), "800.000000");
}

#[test]
fn clock_comes_from_the_options() {
    let opts = prism::LoadOptions {
        clock: 0.25,
        ..prism::LoadOptions::default()
    };
    let l = prism::load(
        prism::Input::Text {
            name: "t.scn",
            text: "#debug str(clock * 4, 0, 1)",
            dir: &root(),
        },
        &opts,
    )
    .unwrap();
    assert_eq!(l.debug_output, "1.0");
}

#[test]
fn maths_functions() {
    for (e, want) in [
        ("abs(-3)", "3.000000"),
        ("sqrt(16)", "4.000000"),
        ("pow(2, 8)", "256.000000"),
        ("exp(0)", "1.000000"),
        ("ln(exp(2))", "2.000000"),
        ("log(1000)", "3.000000"),
        ("sin(pi / 2)", "1.000000"),
        ("cos(pi)", "-1.000000"),
        ("tan(pi / 4)", "1.000000"),
        ("asin(1)", "1.570796"),
        ("acos(0)", "1.570796"),
        ("atan(1)", "0.785398"),
        ("atan2(1, 1)", "0.785398"),
        ("sinh(0) + cosh(0) + tanh(0)", "1.000000"),
        ("radians(180)", "3.141593"),
        ("degrees(pi)", "180.000000"),
        ("min(3, 1, 2)", "1.000000"),
        ("max(3, 1, 2)", "3.000000"),
        ("mod(7, 3)", "1.000000"),
        ("mod(-7, 3)", "-1.000000"),
        ("div(7, 2)", "3.000000"),
        ("div(-7, 2)", "-3.000000"),
        ("floor(-1.5)", "-2.000000"),
        ("ceil(1.2)", "2.000000"),
        ("int(-1.7)", "-1.000000"),
        ("select(-1, 10, 20)", "10.000000"),
        ("select(0, 10, 20)", "20.000000"),
        ("select(0, 10, 20, 30)", "20.000000"),
        ("select(2, 10, 20, 30)", "30.000000"),
        ("bitwise_and(12, 10)", "8.000000"),
        ("bitwise_or(12, 10)", "14.000000"),
        ("bitwise_xor(12, 10)", "6.000000"),
        ("sum(I, 1, 4, I)", "10.000000"),
        ("prod(I, 1, 4, I)", "24.000000"),
    ] {
        assert_eq!(float(e), want, "{e}");
    }
}

#[test]
fn vector_functions() {
    assert_eq!(float("vlength(<3, 4, 0>)"), "5.000000");
    assert_eq!(vector("vnormalize(<0, 3, 4>)"), "0.0000 0.6000 0.8000");
    assert_eq!(float("vdot(<1, 2, 3>, <4, 5, 6>)"), "32.000000");
    assert_eq!(vector("vcross(x, y)"), "0.0000 0.0000 1.0000");
    // POV-Ray's rotation: 90 about y takes +x to -z.
    assert_eq!(vector("vrotate(x, <0, 90, 0>)"), "0.0000 0.0000 -1.0000");
    assert_eq!(vector("vaxis_rotate(x, y, 90)"), "0.0000 0.0000 -1.0000");
    assert_eq!(
        vector("min_extent(sphere { <1, 2, 3>, 1 })"),
        "0.0000 1.0000 2.0000"
    );
    assert_eq!(
        vector("max_extent(sphere { 0, 1 scale 2 })"),
        "2.0000 2.0000 2.0000"
    );
    assert_eq!(float("inside(sphere { 0, 1 }, <0.5, 0, 0>)"), "1.000000");
    assert_eq!(float("inside(sphere { 0, 1 }, <1.5, 0, 0>)"), "0.000000");
}

#[test]
fn string_functions() {
    assert_eq!(debug("#debug concat(\"a\", \"b\", \"c\")"), "abc");
    assert_eq!(debug("#debug str(3.14159, 0, 2)"), "3.14");
    assert_eq!(debug("#debug str(7, -3, 0)"), "007");
    // A negative precision means POV-Ray's default of six decimals.
    assert_eq!(debug("#debug str(1, 0, -1)"), "1.000000");
    assert_eq!(debug("#debug str(12, 5, 1)"), " 12.0");
    assert_eq!(debug("#debug chr(65)"), "A");
    assert_eq!(debug("#debug str(asc(\"A\"), 0, 0)"), "65");
    assert_eq!(debug("#debug substr(\"prism\", 2, 3)"), "ris");
    assert_eq!(debug("#debug strupr(\"ab\")"), "AB");
    assert_eq!(debug("#debug strlwr(\"AB\")"), "ab");
    assert_eq!(debug("#debug str(strlen(\"prism\"), 0, 0)"), "5");
    assert_eq!(debug("#debug str(strcmp(\"a\", \"b\"), 0, 0)"), "-1");
    assert_eq!(debug("#debug str(val(\"2.5\") * 2, 0, 1)"), "5.0");
    assert_eq!(debug("#debug vstr(2, <1, 2>, \"/\", 0, 1)"), "1.0/2.0");
    assert_eq!(debug("#debug \"line\\n\""), "line\n");
}

#[test]
fn declare_local_and_scopes() {
    // #declare changes the innermost visible variable, even a local one; #local is private
    // to the macro.
    let out = debug(
        "#declare A = 1;
         #macro M()
           #local A = 2;
           #declare A = 3;
           #debug str(A, 0, 0)
           #local Hidden = 5;
           #declare Global = 6;
         #end
         M()
         #debug str(A, 0, 0)
         #ifdef (Hidden) #debug \"leak\" #end
         #debug str(Global, 0, 0)",
    );
    assert_eq!(out, "316");
    // Redeclaration with another type is allowed.
    assert_eq!(debug("#declare A = 1; #declare A = \"s\"; #debug A"), "s");
    // #undef removes it.
    assert_eq!(
        debug("#declare A = 1; #undef A #ifndef (A) #debug \"gone\" #end"),
        "gone"
    );
}

#[test]
fn macro_scoping_is_dynamic() {
    // A macro sees the locals of its caller, as POV-Ray's macros do.
    let out = debug(
        "#macro Inner() #debug str(B, 0, 0) #end
         #macro Outer() #local B = 7; Inner() #end
         Outer()",
    );
    assert_eq!(out, "7");
}

#[test]
fn include_files_have_private_locals() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(
        d.path().join("part.inc"),
        "#local Private = 1;\n#declare Public = 2;\n",
    )
    .unwrap();
    let l = prism::load(
        prism::Input::Text {
            name: "t.scn",
            text: "#include \"part.inc\"\n#ifdef (Private) #debug \"leak\" #end\n#debug str(Public, 0, 0)",
            dir: d.path(),
        },
        &prism::LoadOptions::default(),
    )
    .unwrap();
    assert_eq!(l.debug_output, "2");
}

#[test]
fn macro_arguments_by_reference_and_by_value() {
    // A bare identifier is passed by reference; an expression by value.
    let out = debug(
        "#macro Inc(X) #declare X = X + 1; #end
         #declare V = 1;
         Inc(V)
         #debug str(V, 0, 0)
         Inc(V + 0)
         #debug str(V, 0, 0)",
    );
    assert_eq!(out, "22");
}

#[test]
fn macros_return_values_and_recurse() {
    let out = debug(
        "#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end
         #debug str(Fact(5), 0, 0)",
    );
    // `N * Fact(N - 1)` is one value: POV-Ray evaluates it the same way.
    assert_eq!(out, "120");
    let out = debug("#macro Twice(A) (A * 2) #end #debug str(Twice(3) + 1, 0, 0)");
    assert_eq!(out, "7");
    // Optional parameters may be left out.
    let out = debug(
        "#macro O(A, optional B) #ifdef (B) #debug \"b\" #else #debug \"-\" #end #end O(1) O(1, 2)",
    );
    assert_eq!(out, "-b");
}

#[test]
fn if_elseif_else() {
    let t = |v: &str| {
        debug(&format!(
            "#declare A = {v};
             #if (A < 0) #debug \"neg\" #elseif (A = 0) #debug \"zero\" #else #debug \"pos\" #end"
        ))
    };
    assert_eq!(t("-1"), "neg");
    assert_eq!(t("0"), "zero");
    assert_eq!(t("1"), "pos");
}

#[test]
fn while_and_for_loops() {
    assert_eq!(
        debug("#declare I = 0; #while (I < 4) #debug str(I, 0, 0) #declare I = I + 1; #end"),
        "0123"
    );
    assert_eq!(debug("#for (I, 1, 3) #debug str(I, 0, 0) #end"), "123");
    assert_eq!(
        debug("#for (I, 0, 1, 0.25) #debug str(I, 0, 2) #end"),
        "0.000.250.500.751.00"
    );
    assert_eq!(
        debug("#for (I, 3, 0, -1.5) #debug str(I, 0, 1) #end"),
        "3.01.50.0"
    );
    assert_eq!(debug("#for (I, 5, 1) #debug \"x\" #end"), "");
    // The variable stays defined, one step past the end.
    assert_eq!(debug("#for (I, 1, 3) #end #debug str(I, 0, 0)"), "4");
    // #break leaves the innermost loop.
    assert_eq!(
        debug("#for (I, 1, 10) #if (I = 3) #break #end #debug str(I, 0, 0) #end"),
        "12"
    );
}

#[test]
fn switch_falls_through_until_break() {
    let t = |v: &str| {
        debug(&format!(
            "#switch ({v})
               #case (1) #debug \"one \"
               #case (2) #debug \"two \" #break
               #range (3, 5) #debug \"range \"
               #else #debug \"else\"
             #end"
        ))
    };
    assert_eq!(t("1"), "one two ");
    assert_eq!(t("2"), "two ");
    assert_eq!(t("4"), "range else");
    assert_eq!(t("7"), "else");
}

#[test]
fn arrays() {
    assert_eq!(
        debug("#declare A = array[3] { 1, 2, 3 }; #debug str(A[0] + A[2], 0, 0)"),
        "4"
    );
    assert_eq!(
        debug(
            "#declare A = array[2][2] { {1, 2}, {3, 4} }; #declare A[1][0] = 9; #debug str(A[1][0] + A[0][1], 0, 0)"
        ),
        "11"
    );
    assert_eq!(
        debug(
            "#declare A = array[4]; #debug str(dimensions(A), 0, 0) #debug str(dimension_size(A, 1), 0, 0)"
        ),
        "14"
    );
    assert_eq!(
        error_code("#declare A = array[2]; #declare B = A[5];"),
        "prism::eval::array_index"
    );
    assert_eq!(
        error_code("#declare A = array[2]; #declare B = A[1];"),
        "prism::eval::array_unset"
    );
}

#[test]
fn user_functions() {
    assert_eq!(
        debug("#declare F = function(a, b) { a * b + 1 }; #debug str(F(2, 3), 0, 0)"),
        "7"
    );
    assert_eq!(
        debug("#declare G = function { x * 10 + y }; #debug str(G(1, 2, 0), 0, 0)"),
        "12"
    );
}

#[test]
fn version_and_messages() {
    assert_eq!(debug("#version 3.7; #debug str(version, 0, 1)"), "3.7");
    let l = load_text("#warning \"careful\"", &root()).unwrap();
    assert_eq!(l.warnings.len(), 1);
    assert_eq!(l.warnings[0].message, "careful");
    assert_eq!(
        error_code("#error \"stop here\""),
        "prism::directive::error_directive"
    );
}

#[test]
fn default_changes_the_finish_of_later_objects() {
    let l = load_text(
        "#default { finish { ambient 0.4 } }\nsphere { 0, 1 pigment { rgb 1 } }",
        &root(),
    )
    .unwrap();
    let t = l.scene.objects[0].texture.as_ref().unwrap();
    assert_eq!(t.finish.ambient.x, 0.4);
}

#[test]
fn declared_items_take_modifiers() {
    let l = load_text(
        "#declare P = pigment { checker color rgb 1 color rgb 0 }
         #declare F = finish { phong 0.5 }
         #declare T = texture { pigment { P scale 2 } finish { F phong_size 10 } }
         #declare S = sphere { 0, 1 texture { T } }
         object { S translate x }
         #declare C = camera { location <0, 0, -5> look_at 0 }
         camera { C translate y }
         #declare L = light_source { <1, 2, 3> color rgb 1 }
         light_source { L translate x }",
        &root(),
    )
    .unwrap();
    let o = &l.scene.objects[0];
    assert_eq!(o.transform.point(glam::DVec3::ZERO), glam::DVec3::X);
    let t = o.texture.as_ref().unwrap();
    assert_eq!((t.finish.phong, t.finish.phong_size), (0.5, 10.0));
    assert_eq!(l.scene.camera.location, glam::DVec3::new(0.0, 1.0, -5.0));
    assert_eq!(l.scene.lights[0].position, glam::DVec3::new(2.0, 2.0, 3.0));
}

#[test]
fn directives_stand_between_any_two_items() {
    let l = load_text(
        "#declare Big = 1;
         sphere { 0,
           #if (Big) 2 #else 1 #end
           #declare Shade = 0.5;
           pigment { rgb Shade }
           #for (I, 1, 3) translate x #end
         }",
        &root(),
    )
    .unwrap();
    let o = &l.scene.objects[0];
    assert_eq!(
        o.transform.point(glam::DVec3::ZERO),
        glam::DVec3::new(3.0, 0.0, 0.0)
    );
    // Inside an expression too, as POV-Ray reads them: between the tokens of a vector.
    assert_eq!(
        vector("<1, #if (1) 2 #else 5 #end, 3>"),
        "1.0000 2.0000 3.0000"
    );
    assert_eq!(
        vector("<1, #if (0) 2 #else 5 #end, 3>"),
        "1.0000 5.0000 3.0000"
    );
}

#[test]
fn the_token_stream_is_read_as_pov_ray_reads_it() {
    // A block opened in one branch and closed after `#end` (shapes.inc's idiom).
    let l = load_text(
        "#declare M = 0;\n#if (M) merge { #else union { #end\n sphere { 0, 1 } sphere { x, 1 } }",
        &root(),
    )
    .unwrap_or_else(|f| panic!("{:?}", f.diagnostics));
    assert_eq!(l.scene.objects.len(), 1);
    // A branch not taken is never read.
    assert_eq!(
        debug("#if (0) this ) is { not #declare valid #end\n#debug \"read on\""),
        "read on"
    );
    // A macro body is a stretch of tokens expanded where it is called: 3 * 2 + 2.
    assert_eq!(
        debug("#macro Twice(A) A + A #end\n#debug str(3 * Twice(2), 0, 0)"),
        "8"
    );
    // A macro may open a block its caller closes, and a local it returns keeps its value.
    assert_eq!(
        debug(
            "#macro Open() union { #end\n#macro Ten() #local T = 10; T #end\n\
             #declare U = Open() sphere { 0, 1 } sphere { 0, Ten() } };\n#debug \"ok\""
        ),
        "ok"
    );
}

#[test]
fn limits_end_runaway_scenes() {
    assert_eq!(error_code("#while (true) #end"), "prism::limit::iterations");
    assert_eq!(
        error_code("#macro R(N) R(N + 1) #end R(0)"),
        "prism::limit::depth"
    );
    assert_eq!(
        error_code("#macro R(N) R(N + 1) #end #declare A = R(0);"),
        "prism::limit::depth"
    );
    assert_eq!(
        // A function is declared once its body is read: it cannot call itself.
        error_code("#declare F = function(a) { F(a) }; #declare A = F(1);"),
        "prism::eval::undeclared"
    );
}

#[test]
fn copies_of_declared_objects_count_towards_the_object_limit() {
    // Each pass copies everything so far: the limit counts what the copies hold.
    let text = "#declare D = sphere { 0, 1 }\n\
                #for (I, 1, 100000) #declare D = union { object { D } sphere { 0, 1 } } #end";
    let opts = prism::LoadOptions {
        limits: prism::Limits {
            max_objects: 10_000,
            ..prism::Limits::default()
        },
        ..prism::LoadOptions::default()
    };
    let f = prism::load(
        prism::Input::Text {
            name: "t.scn",
            text,
            dir: &root(),
        },
        &opts,
    )
    .unwrap_err();
    assert_eq!(f.diagnostics[0].code, "prism::limit::objects");
}

#[test]
fn an_include_that_includes_itself_hits_the_depth_limit() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("self.inc"), "#include \"self.inc\"\n").unwrap();
    let f = prism::load(
        prism::Input::Text {
            name: "t.scn",
            text: "#include \"self.inc\"",
            dir: d.path(),
        },
        &prism::LoadOptions::default(),
    )
    .unwrap_err();
    assert_eq!(f.diagnostics[0].code, "prism::limit::depth");
}

#[test]
fn reads_outside_the_allowed_folders_are_refused() {
    let outside = tempfile::tempdir().unwrap();
    std::fs::write(outside.path().join("secret.inc"), "#declare S = 1;").unwrap();
    let scene_dir = tempfile::tempdir().unwrap();
    let text = format!(
        "#include \"{}\"",
        outside.path().join("secret.inc").display()
    );
    let load = |allow: Vec<std::path::PathBuf>| {
        prism::load(
            prism::Input::Text {
                name: "t.scn",
                text: &text,
                dir: scene_dir.path(),
            },
            &prism::LoadOptions {
                allow_paths: allow,
                ..prism::LoadOptions::default()
            },
        )
    };
    let f = load(vec![]).unwrap_err();
    assert_eq!(f.diagnostics[0].code, "prism::io::refused_path");
    assert!(
        f.diagnostics[0]
            .help
            .as_deref()
            .unwrap()
            .contains("--allow-path")
    );
    assert!(load(vec![outside.path().to_path_buf()]).is_ok());
}

#[test]
fn includes_search_the_include_paths_then_the_library() {
    let lib = tempfile::tempdir().unwrap();
    std::fs::write(lib.path().join("mine.inc"), "#declare Mine = 3;").unwrap();
    let scene_dir = tempfile::tempdir().unwrap();
    let l = prism::load(
        prism::Input::Text {
            name: "t.scn",
            text: "#include \"mine.inc\"\n#include \"colors.inc\"\n#debug str(Mine + Red.red, 0, 0)",
            dir: scene_dir.path(),
        },
        &prism::LoadOptions {
            include_paths: vec![lib.path().to_path_buf()],
            ..prism::LoadOptions::default()
        },
    )
    .unwrap();
    assert_eq!(l.debug_output, "4");
}

#[test]
fn up_to_twenty_independent_errors_are_reported() {
    let text: String = (0..30)
        .map(|i| format!("sphere {{ 0, Undeclared{i} }}\n"))
        .collect();
    let f = load_text(&text, &root()).unwrap_err();
    let errors = f.diagnostics.iter().filter(|d| d.is_error()).count();
    assert_eq!(errors, 20);
    // Each on its own line.
    let lines: std::collections::BTreeSet<u32> = f
        .diagnostics
        .iter()
        .filter_map(|d| d.span)
        .map(|s| s.start)
        .collect();
    assert_eq!(lines.len(), 20);
}

#[test]
fn a_light_in_a_union_moves_with_it() {
    let l = load_text(
        "#declare Lamp = union { sphere { 0, 0.1 } light_source { <0, 1, 0> color rgb 1 } }
         object { Lamp translate <5, 0, 0> }",
        &root(),
    )
    .unwrap();
    assert_eq!(l.scene.lights.len(), 1);
    assert_eq!(l.scene.lights[0].position, glam::DVec3::new(5.0, 1.0, 0.0));
}

#[test]
fn a_matrix_column_of_zeros_scales_by_one() {
    let l = load_text(
        "sphere { 0, 1 matrix <0,0,0, 0,1,0, 0,0,1, 2,0,0> }",
        &root(),
    )
    .unwrap();
    assert_eq!(l.warnings[0].code, "prism::eval::zero_scale");
    let t = l.scene.objects[0].transform;
    assert_eq!(t.point(glam::DVec3::X), glam::DVec3::new(3.0, 0.0, 0.0));
}

#[test]
fn object_takes_an_object_written_in_place() {
    let l = load_text(
        "object { sphere { 0, 1 } translate x*3 }\nobject { object { box { 0, 1 } } scale 2 }",
        &root(),
    )
    .unwrap();
    assert_eq!(l.scene.objects.len(), 2);
    assert_eq!(error_code("object { 3 }"), "prism::eval::type");
}

/// The numbers a scene's `#debug` lines print, one per line.
fn debug_numbers(text: &str) -> Vec<f64> {
    debug(text)
        .lines()
        .map(|l| l.trim().parse().expect("a number per line"))
        .collect()
}

#[test]
fn rand_advances_its_seed_stream_and_streams_repeat_by_seed() {
    let draws = |seed: i32| {
        debug_numbers(&format!(
            "#declare R = seed({seed});
             #declare I = 0;
             #while (I < 5) #debug concat(str(rand(R), 0, 12), \"\\n\") #declare I = I + 1; #end"
        ))
    };
    let a = draws(42);
    assert_eq!(a.len(), 5);
    assert!(a.iter().all(|r| (0.0..=1.0).contains(r)), "{a:?}");
    assert!(a.windows(2).all(|w| w[0] != w[1]), "rand repeats: {a:?}");
    assert_eq!(draws(42), a, "the same seed gives the same sequence");
    assert_ne!(draws(43), a, "another seed gives another sequence");
    // A copy of the identifier, or a macro parameter, is the same stream.
    let shared = debug_numbers(
        "#declare R = seed(42);
         #declare Q = R;
         #macro Draw(S) rand(S) #end
         #debug concat(str(rand(R), 0, 12), \"\\n\")
         #debug concat(str(rand(Q), 0, 12), \"\\n\")
         #debug concat(str(Draw(R), 0, 12), \"\\n\")",
    );
    assert_eq!(shared, a[..3]);
}

#[test]
fn a_rand_placement_loop_puts_each_object_somewhere_else() {
    let l = load_text(
        "#declare R = seed(7);
         #for (I, 1, 50)
           sphere { 0, 0.1 translate <rand(R), rand(R), rand(R)> * 10 }
         #end",
        &root(),
    )
    .unwrap();
    let mut centres: Vec<[u64; 3]> = l
        .scene
        .objects
        .iter()
        .map(|o| {
            o.transform
                .point(glam::DVec3::ZERO)
                .to_array()
                .map(f64::to_bits)
        })
        .collect();
    assert_eq!(centres.len(), 50);
    centres.sort();
    centres.dedup();
    assert_eq!(centres.len(), 50, "two spheres share a centre");
}

#[test]
fn rand_of_anything_but_a_seed_stream_is_an_error() {
    assert_eq!(
        error_code("#declare X = rand(42);"),
        "prism::eval::expected_seed"
    );
    assert_eq!(
        error_code("#declare X = rand(\"a\");"),
        "prism::eval::expected_seed"
    );
}

#[test]
fn inline_transform_blocks_act_like_the_transforms_they_hold() {
    // Everywhere `transform Name` works, `transform { ... }` must give the same result as the
    // transforms written out, in their order.
    let with = |mods: &str| {
        load_text(
            &format!(
                "camera {{ location <0, 0, -5> look_at 0 {mods} }}
                 light_source {{ <0, 5, 0> color rgb 1 {mods} }}
                 sphere {{ 0, 1 {mods}
                   pigment {{ checker rgb 1, rgb 0 {mods} }} }}
                 sphere {{ 0, 1 texture {{ pigment {{ rgb 1 }} {mods} }} }}
                 #declare L = light_source {{ 0 color rgb 1 }}
                 object {{ L {mods} }}"
            ),
            &root(),
        )
        .unwrap_or_else(|f| panic!("{}", f.diagnostics[0].plain(&f.sources)))
        .scene
    };
    let block = with("transform { translate x rotate y*90 }");
    let written = with("translate x rotate y*90");
    let none = with("");
    let o = |s: &prism::Scene, i: usize| s.objects[i].transform.point(glam::DVec3::ZERO);
    let near = |a: glam::DVec3, b: glam::DVec3| (a - b).length() < 1e-12;
    assert!(near(o(&block, 0), o(&written, 0)));
    assert!(near(o(&block, 0), glam::DVec3::new(0.0, 0.0, -1.0)));
    assert_eq!(block.objects[0].texture, written.objects[0].texture);
    assert_ne!(block.objects[0].texture, none.objects[0].texture);
    assert_eq!(block.objects[1].texture, written.objects[1].texture);
    assert_ne!(block.objects[1].texture, none.objects[1].texture);
    assert!(near(block.camera.location, written.camera.location));
    assert!(!near(block.camera.location, none.camera.location));
    assert_eq!(block.lights.len(), 2);
    for i in 0..2 {
        assert!(near(block.lights[i].position, written.lights[i].position));
        assert!(!near(block.lights[i].position, none.lights[i].position));
    }
}

#[test]
fn inverse_inverts_the_whole_transform_block_wherever_it_stands() {
    let centre = |text: &str| {
        load_text(text, &root()).unwrap().scene.objects[0]
            .transform
            .point(glam::DVec3::ZERO)
    };
    // The inverse of "scale 2, then translate x" takes the origin to -x/2.
    let want = glam::DVec3::new(-0.5, 0.0, 0.0);
    for text in [
        "sphere { 0, 1 transform { scale 2 translate x inverse } }",
        "sphere { 0, 1 transform { inverse scale 2 translate x } }",
        "sphere { 0, 1 transform { scale 2 inverse translate x } }",
        "#declare T = transform { scale 2 translate x }
         sphere { 0, 1 transform { T inverse } }",
        "#declare T = transform { inverse scale 2 translate x }
         sphere { 0, 1 transform T }",
    ] {
        assert_eq!(centre(text), want, "{text}");
    }
    // After the block's brace, `inverse` is the object's own flag, as in POV-Ray.
    let l = load_text("sphere { 0, 1 transform { translate x } inverse }", &root()).unwrap();
    assert_eq!(
        l.scene.objects[0].transform.point(glam::DVec3::ZERO),
        glam::DVec3::X
    );
    assert!(l.scene.objects[0].flags.inverse);
}

#[test]
fn light_modifiers_take_effect_in_any_order() {
    let light = |body: &str| {
        load_text(
            &format!("light_source {{ <0, 5, 0> color rgb 1 {body} }}"),
            &root(),
        )
        .unwrap()
        .scene
        .lights[0]
            .clone()
    };
    let spot = light("spotlight point_at <1, 0, 0> radius 10 falloff 20 tightness 5");
    assert_eq!(
        light("point_at <1, 0, 0> radius 10 falloff 20 tightness 5 spotlight"),
        spot
    );
    assert_eq!(
        light("radius 10 spotlight tightness 5 point_at <1, 0, 0> falloff 20"),
        spot
    );
    let prism::scene::light::LightKind::Spot(s) = spot.kind else {
        panic!("not a spotlight: {spot:?}");
    };
    assert_eq!(
        (s.point_at, s.radius, s.falloff, s.tightness),
        (glam::DVec3::X, 10.0, 20.0, 5.0)
    );
    // A transform moves an aim written before it, and not one written after.
    let moved = light("point_at <1, 0, 0> translate y spotlight");
    let prism::scene::light::LightKind::Spot(s) = moved.kind else {
        panic!("not a spotlight: {moved:?}");
    };
    assert_eq!(s.point_at, glam::DVec3::new(1.0, 1.0, 0.0));
    assert_eq!(
        light("point_at <1, 0, 0> parallel").kind,
        prism::scene::light::LightKind::Parallel {
            point_at: glam::DVec3::X
        }
    );
    let area = light("area_light <1, 0, 0>, <0, 0, 1>, 3, 3 adaptive 1 jitter circular orient");
    assert_eq!(
        light("adaptive 1 jitter circular orient area_light <1, 0, 0>, <0, 0, 1>, 3, 3"),
        area
    );
    let a = area.area.unwrap();
    assert_eq!(
        (a.adaptive, a.jitter, a.circular, a.orient),
        (Some(1), true, true, true)
    );
    // POV-Ray 3.7 refuses spot parameters before `spotlight`: Prism says so, once a keyword.
    let warnings = |body: &str| -> Vec<&'static str> {
        load_text(&format!("light_source {{ 0 color rgb 1 {body} }}"), &root())
            .unwrap()
            .warnings
            .iter()
            .map(|w| w.code.as_str())
            .collect()
    };
    assert_eq!(
        warnings("point_at x radius 10 spotlight"),
        ["prism::compat::spot_order"; 2]
    );
    assert!(warnings("spotlight point_at x radius 10").is_empty());
    assert!(warnings("parallel point_at x").is_empty());
}

#[test]
fn a_texture_on_an_object_that_has_one_is_a_layer_over_it() {
    let l = load_text(
        "sphere { 0, 1 texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgb <0, 0, 1> } } }
         #declare S = sphere { 0, 1 texture { pigment { rgb <1, 0, 0> } } }
         object { S texture { pigment { rgb <0, 1, 0> } } }
         #declare T = texture { pigment { rgb 1 } } texture { pigment { rgb 0.5 } }
         sphere { 0, 1 texture { T } texture { pigment { rgb 0 } } }",
        &root(),
    )
    .unwrap();
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    // Each object's layers, top first: the last written on top, as POV-Ray links them (a
    // declared object's texture included).
    let layers = |i: usize| -> Vec<glam::DVec3> {
        l.scene.objects[i]
            .texture
            .as_ref()
            .unwrap()
            .layers()
            .map(|t| {
                t.pigment
                    .colour_at(glam::DVec3::ZERO, glam::DVec2::ZERO)
                    .rgb
            })
            .collect()
    };
    let rgb = glam::DVec3::new;
    assert_eq!(layers(0), [rgb(0.0, 0.0, 1.0), rgb(1.0, 0.0, 0.0)]);
    assert_eq!(layers(1), [rgb(0.0, 1.0, 0.0), rgb(1.0, 0.0, 0.0)]);
    assert_eq!(
        layers(2),
        [rgb(0.0, 0.0, 0.0), rgb(0.5, 0.5, 0.5), rgb(1.0, 1.0, 1.0)]
    );
}

#[test]
fn materials_can_be_declared_and_used_in_objects() {
    let l = load_text(
        "#declare M = material { texture { pigment { rgb <1, 0, 0> } } interior { ior 1.5 } }
         sphere { 0, 1 material { M } }
         sphere { 0, 1 material { texture { pigment { rgb <0, 1, 0> } } interior { ior 1.3 } } }
         sphere { 0, 1 material { M interior { ior 2 } } }",
        &root(),
    )
    .unwrap_or_else(|f| panic!("{}", f.diagnostics[0].plain(&f.sources)));
    let part = |i: usize| {
        let o = &l.scene.objects[i];
        let c = o
            .texture
            .as_ref()
            .unwrap()
            .pigment
            .colour_at(glam::DVec3::ZERO, glam::DVec2::ZERO);
        (c.rgb, o.interior.unwrap().ior)
    };
    assert_eq!(part(0), (glam::DVec3::X, 1.5));
    assert_eq!(part(1), (glam::DVec3::Y, 1.3));
    assert_eq!(part(2), (glam::DVec3::X, 2.0));
    assert_eq!(
        error_code("#declare P = pigment { rgb 1 }\nsphere { 0, 1 material { P } }"),
        "prism::eval::type"
    );
}

#[test]
fn an_orthographic_angle_sizes_the_view_at_the_look_at_distance() {
    let cam = |text: &str| load_text(text, &root()).unwrap().scene.camera;
    // POV-Ray 3.7: as wide as a perspective camera of that angle sees at look_at (measured
    // against POV-Ray's renders of a sphere).
    let c = cam("camera { orthographic location <0, 0, -5> look_at 0 angle 60 }");
    let width = 2.0 * 5.0 * 30f64.to_radians().tan();
    assert!((c.right.length() - width).abs() < 1e-9, "{:?}", c.right);
    assert!((c.up.length() - width / 1.33).abs() < 1e-9, "{:?}", c.up);
    // Without look_at the distance is to POV-Ray's default look_at, <0, 0, 1>.
    let c = cam("camera { orthographic location <0, 0, -5> angle 60 }");
    assert!((c.right.length() - 6.0 / 5.0 * width).abs() < 1e-9);
    // A perspective camera's angle still sets only its direction's length.
    let c = cam("camera { location <0, 0, -5> look_at 0 angle 60 }");
    assert!((c.right.length() - 1.33).abs() < 1e-12);
}

#[test]
fn the_token_limit_ends_a_loop_that_does_too_much_on_each_pass() {
    // 1,000 passes, under any iteration limit, each reading about 2,000 tokens.
    let body = "#declare X = 1 + 1;".repeat(300);
    let text = format!("#for (I, 1, 1000) {body} #end\nsphere {{ 0, 1 }}");
    let load = |max_tokens| {
        prism::load(
            prism::Input::Text {
                name: "t.scn",
                text: &text,
                dir: &root(),
            },
            &prism::LoadOptions {
                limits: prism::Limits {
                    max_tokens,
                    ..prism::Limits::default()
                },
                ..prism::LoadOptions::default()
            },
        )
    };
    let f = load(100_000).unwrap_err();
    let errors: Vec<_> = f.diagnostics.iter().filter(|d| d.is_error()).collect();
    assert_eq!(
        errors.len(),
        1,
        "one report, not one per statement after it"
    );
    assert_eq!(errors[0].code, "prism::limit::tokens");
    // The same scene within a limit that allows its 2.1 million tokens loads.
    assert!(load(3_000_000).is_ok());
}

#[test]
fn looks_like_puts_a_shadowless_object_at_the_light() {
    let scene = load_text(
        "#declare L = light_source { <1, 0, 0> rgb 1 looks_like { sphere { 0, 0.5 } scale 2 } }\n\
         light_source { L translate <3, 4, 5> }\n\
         light_source { L translate <-3, 0, 0> }",
        &root(),
    )
    .unwrap()
    .scene;
    assert_eq!(scene.lights.len(), 2);
    assert!(scene.lights.iter().all(|l| l.looks_like.is_none()));
    assert_eq!(scene.objects.len(), 2);
    let centre = |i: usize| {
        let b = scene.objects[i].bounds();
        (b.min + b.max) * 0.5
    };
    assert!((centre(0) - glam::DVec3::new(5.0, 4.0, 5.0)).length() < 1e-9);
    assert!((centre(1) - glam::DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-9);
    let b = scene.objects[0].bounds();
    assert!(
        ((b.max - b.min).x - 2.0).abs() < 1e-9,
        "moved to the light, then scaled: {b:?}"
    );
    assert!(scene.objects.iter().all(|o| o.flags.no_shadow));
}

/// A declaration that fails inside a block a macro opened is read on after it, so what follows
/// is checked too (math.inc's `#declare fn_grad = fn_Gradient(fn_test)` once failed so, and the
/// rest of func_gradient.pov read as the abandoned block's contents and loaded as valid).
#[test]
fn a_declaration_that_fails_in_a_macro_leaves_its_blocks_behind() {
    let text = "#macro Make() sphere { 0, 1 frobnicate 2 } #end\n\
                #declare A = Make()\n\
                sphere { 0, 1 pigment { pavement } }\n";
    let Err(f) = load_text(text, &root()) else {
        panic!("the scene loaded");
    };
    let features = prism::diag::unsupported_features(&f.diagnostics);
    assert!(
        features.iter().any(|(f, _)| *f == "pavement"),
        "{:?}",
        f.diagnostics.iter().map(|d| &d.message).collect::<Vec<_>>()
    );
}

/// A colour worked out in an expression takes the components written after it, as a colour
/// name does (biscuit.pov's `pigment { Orange*0.8 filter 0.6 }`).
#[test]
fn a_colour_expression_takes_the_components_after_it() {
    assert_eq!(
        debug(
            "#declare O = color rgb <1, 0.5, 0>;\n\
             #declare C = O * 0.8 filter 0.6;\n\
             #debug vstr(5, C, \" \", 0, 2)"
        ),
        "0.80 0.40 0.00 0.60 0.00"
    );
}
