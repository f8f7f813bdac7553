#pragma once
// Pictures of a run's fields as PNG: the body's surface grid (the note's Fig. 2) and the pressure
// coefficient on the body and on the symmetry plane y = 0 (Fig. 3), side views in body axes
// (x aft to the right, z up), with a title and a Cp scalar bar.
#include <string>

namespace ft::viz {

// mesh_vtu: a mesh.vtu written by `freetrim mesh` (boundary triangles tagged 1 = body).
void render_surface_grid(const std::string& mesh_vtu, const std::string& title, const std::string& png,
                         int width = 1000, int height = 800);

// fields_vtu: a fields.vtu of a run (cell array "cp"); the body is the boundary within
// body_radius of the centre of gravity, the plane cut the cells at y = 0.
void render_pressure(const std::string& fields_vtu, const std::string& title, const std::string& png,
                     double cp_min, double cp_max, int width = 1000, int height = 800, double body_radius = 1.5);

}  // namespace ft::viz
