// Iridescence: thin films on three spheres, without turbulence, with it, and thick with a
// metallic highlight, under two lights; the film's wavelengths set in global_settings.
// Tests: POV-Ray's interference factor on each light's diffuse and highlights, the film's
// thickness varied by its turbulence, irid_wavelength.
#version 3.7;
global_settings { assumed_gamma 1.0 irid_wavelength rgb <0.65, 0.5, 0.4> }
camera { location <0, 0, -7> look_at 0 angle 45 }
light_source { <-10, 15, -20> color rgb 1 }
light_source { <10, -5, -10> color rgb 0.4 }
sphere { <-2.2, 0, 0>, 1 pigment { rgb 0.5 } finish { phong 0.8 irid { 0.5 thickness 0.5 } } }
sphere { <0, 0, 0>, 1 pigment { rgb <0.3, 0.4, 0.6> } finish { phong 0.8 irid { 0.4 thickness 2 turbulence 0.7 } } }
sphere { <2.2, 0, 0>, 1 pigment { rgb <0.6, 0.5, 0.2> } finish { specular 0.8 metallic irid { 0.7 thickness 6 turbulence <0.2, 5, 5> } } }
