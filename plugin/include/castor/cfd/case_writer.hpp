#pragma once
// An OpenFOAM case from a CfdCase, complete: every dictionary the meshing and the solver read is
// written out here (none is included from OpenFOAM's own etc/ folder), so the case's text is all
// its inputs and its hash identifies it.
//
// The mesh (blockMesh, surfaceFeatureExtract, snappyHexMesh with prism layers):
//   - a box of cubic background cells of edge h_bg = 2^4 h_s around the body, h_s the surface
//     cell, h_s = L / (surface_cells_per_length ratio^(level - 1)); the box reaches 3 L ahead of
//     the body, 6 L behind it (the water streams towards -x) and 3 L to the sides; an oscillation in
//     still water gets 3 L on every side;
//   - the surface refined to h_s, shells of h_s 2, 4, 8 within 0.1 L, 0.3 L and 0.8 L of it (distance
//     from the surface), the wake (a cylinder from the body's centre along the stream, 2 L long at
//     h_s 4 and 5 L long at h_s 8) and `prism_layers` layers on the body;
//   - a plate's edges kept sharp (surfaceFeatureExtract's edges at 30 degrees and more, snapped to).
// The flow: simpleFoam (steady, SIMPLEC) or pimpleFoam (unsteady, the whole mesh moved rigidly by
// solidBody tabulated6DoFMotion from a table castor writes), incompressible, Newtonian
// (transportProperties nu), laminar or k-omega SST with Spalding's wall law for nu_t at the body
// (valid at any y+); far field: OpenFOAM's freestream conditions on all six faces of the box
// (inflow or outflow per face, so any direction of the stream). Function objects: forces (the
// body's force and moment, pressure and viscous parts), yPlus, solverInfo (residuals).

#include <map>
#include <string>

#include "castor/cfd/cfd_case.hpp"

namespace castor::cfd {

/// The case's files: path relative to the case folder -> its text. The body's surface is
/// constant/triSurface/body.stl (ASCII STL).
using CaseFiles = std::map<std::string, std::string>;

/// Everything the tools read. std::invalid_argument for a case that cannot be written (a
/// non-finite number, an empty surface, no oscillation period).
CaseFiles caseFiles(const CfdCase& c);

/// SHA-256 (hex) over the files in path order, each as its path, a NUL, its text and a NUL:
/// the case's identity. The same case gives the same hash on every machine.
std::string caseHash(const CaseFiles& files);

/// Writes the files under `dir` (made if needed); castor::WriteError if the system refuses.
void writeCaseFiles(const CaseFiles& files, const std::string& dir);

/// The grid's cell sizes, m: the surface cell h_s and the background cell h_bg = 16 h_s.
struct GridSizes {
  double surface_m = 0.0, background_m = 0.0;
};
GridSizes gridSizes(const CfdCase& c);

/// The steady stream's or the oscillation's motion table (time, translation, rotation in degrees
/// about moment_point_B) as tabulated6DoFMotion reads it; the prescribed displacement q(t).
double oscillationDisplacement(const Oscillation& o, double t_s);

}  // namespace castor::cfd
