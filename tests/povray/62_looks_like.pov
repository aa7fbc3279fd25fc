// looks_like: lamps that show where their lights are.
// Tests: an object moved to its light's position (before its own modifiers), casting no shadow
// so the light shines through it; a declared lamp placed twice with different transforms; a lamp
// inside a union taking the union's texture; a spotlight whose shape turns with it.
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
background { rgb <0.1, 0.1, 0.15> }
plane { y, 0 pigment { checker rgb 0.8, rgb 0.4 } finish { ambient 0.1 } }
sphere { <-1.5, 0.5, 1>, 0.5 pigment { rgb <0.9, 0.3, 0.2> } }
box { <0.8, 0, 0.5>, <1.8, 1, 1.5> pigment { rgb <0.2, 0.5, 0.9> } }

#declare Lamp = light_source {
  <0, 0, 0> rgb <1, 0.9, 0.7> * 0.6
  looks_like {
    sphere { 0, 0.25 pigment { rgbf <1, 1, 0.6, 0.5> } finish { ambient 1 diffuse 0 } }
  }
}
light_source { Lamp translate <-2, 2.5, -1> }
light_source { Lamp scale 1.5 translate <2.5, 3, -0.5> }

// A light in a union: its shape takes the union's texture, and moves with the union.
union {
  cylinder { <0, 0, 0>, <0, 1.6, 0>, 0.05 }
  light_source {
    <0, 1.9, 0> rgb 0.4
    looks_like { box { -0.15, 0.15 rotate 45 * y } }
  }
  pigment { rgb <0.3, 0.9, 0.4> }
  finish { ambient 0.6 }
  translate <0, 0, 2.5>
}

// A spotlight whose shade is a cone pointing along -y, turned with the light.
light_source {
  <0, 0, 0> rgb 0.8
  spotlight point_at <0, -1, 0> radius 20 falloff 30
  looks_like {
    cone { <0, 0.3, 0>, 0.05, <0, -0.1, 0>, 0.25 open
           pigment { rgb <0.9, 0.9, 0.2> } finish { ambient 0.8 } }
    scale 1.2
  }
  rotate -25 * z
  translate <-0.3, 2.8, 0.8>
}
