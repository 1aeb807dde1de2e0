#include "castor/cfd/case_writer.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "castor/cfd/foam_text.hpp"
#include "castor/cfd/rigid_motion.hpp"
#include "castor/core/errors.hpp"
#include "castor/cfd/stl_text.hpp"
#include "castor/io/csv_writer.hpp"
#include "castor/io/sha256.hpp"

namespace castor::cfd {

namespace fs = std::filesystem;

namespace {

constexpr int kSurfaceLevel = 4;  // snappyHexMesh's refinement level at the body: h_s = h_bg / 2^4

std::string n(double v) { return foamNumber(v); }
std::string v3(const Vec3& v) { return foamVector(v); }

// The box the mesh fills, body axes: from the body's centre, `ahead` along +x (where the body
// goes; the water comes from there), `behind` along -x, `side` along +-y and +-z, each rounded up
// to whole background cells.
struct Domain {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  Eigen::Vector3i cells = Eigen::Vector3i::Zero();
};

Domain domainFor(const CfdCase& c, double h_bg) {
  const double L = c.body.length_m;
  const bool still = c.speed_mps() == 0.0;
  const double ahead = 3.0 * L, behind = still ? 3.0 * L : 6.0 * L, side = 3.0 * L;
  Domain d;
  const Vec3 lo(-behind, -side, -side), hi(ahead, side, side);
  for (int i = 0; i < 3; ++i) {
    const int cells = static_cast<int>(std::ceil((hi[i] - lo[i]) / h_bg - 1e-9));
    d.cells[i] = cells;
    // Centred on the body so the cells sit symmetrically about it (a symmetric body meshes
    // symmetrically, and mirrored cases agree).
    const double half = 0.5 * cells * h_bg, mid = 0.5 * (hi[i] + lo[i]);
    d.min[i] = c.body.centre_B[i] + mid - half;
    d.max[i] = c.body.centre_B[i] + mid + half;
  }
  return d;
}

std::string blockMeshDict(const Domain& d) {
  std::ostringstream s;
  s << foamHeader("dictionary", "blockMeshDict") << "convertToMeters 1;\n\nvertices\n(\n";
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const int ii = (j == 0) ? i : 1 - i;  // counter-clockwise in each z plane
        s << "    " << v3(Vec3(ii ? d.max.x() : d.min.x(), j ? d.max.y() : d.min.y(), k ? d.max.z() : d.min.z())) << "\n";
      }
  s << ");\n\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (" << d.cells.x() << " " << d.cells.y() << " " << d.cells.z()
    << ") simpleGrading (1 1 1)\n);\n\nedges\n(\n);\n\n"
    << "boundary\n(\n    farfield\n    {\n        type patch;\n        faces\n        (\n"
    << "            (0 4 7 3)\n            (1 2 6 5)\n            (0 1 5 4)\n            (3 7 6 2)\n"
    << "            (0 3 2 1)\n            (4 5 6 7)\n        );\n    }\n);\n\nmergePatchPairs\n(\n);\n";
  return s.str();
}

std::string surfaceFeatureExtractDict() {
  return foamHeader("dictionary", "surfaceFeatureExtractDict") +
         "body.stl\n{\n    extractionMethod    extractFromSurface;\n"
         "    // Edges whose faces meet at 30 degrees or more (included angle 150 or less) are features.\n"
         "    includedAngle       150;\n    subsetFeatures\n    {\n        nonManifoldEdges    no;\n"
         "        openEdges           yes;\n    }\n    writeObj            no;\n}\n";
}

// The stream's direction in body axes (where the water goes); +x-less for still water.
Vec3 streamDirection(const CfdCase& c) {
  const double V = c.speed_mps();
  return V > 0.0 ? Vec3(-c.velocity_B / V) : Vec3(-1.0, 0.0, 0.0);
}

std::string meshQuality() {
  // OpenFOAM's own defaults (etc/caseDicts/meshQualityDict of v1912), written out so the case
  // does not depend on the installation's file; relaxed after the first layer iterations.
  return "meshQualityControls\n{\n    maxNonOrtho 65;\n    maxBoundarySkewness 20;\n    maxInternalSkewness 4;\n"
         "    maxConcave 80;\n    minVol 1e-30;\n    minTetQuality 1e-30;\n    minArea -1;\n    minTwist 0.02;\n"
         "    minDeterminant 0.001;\n    minFaceWeight 0.05;\n    minVolRatio 0.01;\n    minTriangleTwist -1;\n"
         "    nSmoothScale 4;\n    errorReduction 0.75;\n    relaxed\n    {\n        maxNonOrtho 75;\n    }\n}\n";
}

std::string snappyHexMeshDict(const CfdCase& c, const Domain& d, double h_bg) {
  const double L = c.body.length_m;
  const bool stream = c.speed_mps() > 0.0;
  const Vec3 dir = streamDirection(c);
  const double radius = 0.6 * std::max(c.body.extent_m.y(), c.body.extent_m.z());
  // A point in the water: near a corner of the box, off every cell face.
  const Vec3 inside = d.min + Vec3(0.537, 0.463, 0.419) * h_bg;
  std::ostringstream s;
  s << foamHeader("dictionary", "snappyHexMeshDict") << "castellatedMesh true;\nsnap            true;\naddLayers       "
    << (c.grid.prism_layers > 0 ? "true" : "false") << ";\n\ngeometry\n{\n    body.stl\n    {\n        type triSurfaceMesh;\n"
    << "        name body;\n    }\n";
  if (stream) {
    s << "    wakeNear\n    {\n        type searchableCylinder;\n        point1 " << v3(c.body.centre_B) << ";\n        point2 "
      << v3(c.body.centre_B + 2.0 * L * dir) << ";\n        radius " << n(radius) << ";\n    }\n"
      << "    wakeFar\n    {\n        type searchableCylinder;\n        point1 " << v3(c.body.centre_B) << ";\n        point2 "
      << v3(c.body.centre_B + 5.0 * L * dir) << ";\n        radius " << n(1.5 * radius) << ";\n    }\n";
  }
  s << "}\n\ncastellatedMeshControls\n{\n    maxLocalCells 20000000;\n    maxGlobalCells 40000000;\n"
    << "    minRefinementCells 0;\n    maxLoadUnbalance 0.1;\n    nCellsBetweenLevels 3;\n    features\n    (\n";
  if (c.body.sharp_edges)
    s << "        {\n            file \"body.eMesh\";\n            level " << kSurfaceLevel << ";\n        }\n";
  s << "    );\n    refinementSurfaces\n    {\n        body\n        {\n            level (" << kSurfaceLevel << " "
    << kSurfaceLevel << ");\n            patchInfo\n            {\n                type wall;\n            }\n        }\n    }\n"
    << "    resolveFeatureAngle 30;\n    refinementRegions\n    {\n        body\n        {\n            mode distance;\n"
    << "            levels ((" << n(0.1 * L) << " " << kSurfaceLevel - 1 << ") (" << n(0.3 * L) << " " << kSurfaceLevel - 2
    << ") (" << n(0.8 * L) << " " << kSurfaceLevel - 3 << "));\n        }\n";
  if (stream)
    s << "        wakeNear\n        {\n            mode inside;\n            levels ((1e15 " << kSurfaceLevel - 2
      << "));\n        }\n"
      << "        wakeFar\n        {\n            mode inside;\n            levels ((1e15 " << kSurfaceLevel - 3
      << "));\n        }\n";
  s << "    }\n    locationInMesh " << v3(inside) << ";\n    allowFreeStandingZoneFaces true;\n}\n\n"
    << "snapControls\n{\n    nSmoothPatch 3;\n    tolerance 2.0;\n    nSolveIter 100;\n    nRelaxIter 5;\n"
    << "    nFeatureSnapIter 10;\n    implicitFeatureSnap false;\n    explicitFeatureSnap "
    << (c.body.sharp_edges ? "true" : "false") << ";\n    multiRegionFeatureSnap false;\n}\n\n"
    << "addLayersControls\n{\n    relativeSizes true;\n    layers\n    {\n        body\n        {\n            nSurfaceLayers "
    << c.grid.prism_layers << ";\n        }\n    }\n    expansionRatio 1.2;\n    finalLayerThickness 0.4;\n"
    << "    minThickness 0.05;\n    nGrow 0;\n    featureAngle 130;\n    slipFeatureAngle 30;\n    nRelaxIter 5;\n"
    << "    nSmoothSurfaceNormals 1;\n    nSmoothNormals 3;\n    nSmoothThickness 10;\n    maxFaceThicknessRatio 0.5;\n"
    << "    maxThicknessToMedialRatio 0.3;\n    minMedialAxisAngle 90;\n    nBufferCellsNoExtrude 0;\n    nLayerIter 50;\n"
    << "}\n\n"
    << meshQuality() << "\nmergeTolerance 1e-6;\n";
  return s.str();
}

// The unsteady run's time: its cycle, steps per cycle and cycles, from the oscillation or the table.
struct UnsteadyTiming {
  double period_s = 1.0, cycles = 1.0;
  int steps_per_cycle = 1;
  double dt_s() const { return period_s / steps_per_cycle; }
};

UnsteadyTiming unsteadyTiming(const CfdCase& c) {
  if (c.tabulated) return {c.tabulated->period_s, c.tabulated->cycles, c.tabulated->steps_per_cycle};
  return {1.0 / c.oscillation->frequency_hz, c.oscillation->cycles, c.oscillation->steps_per_cycle};
}

std::string functionObjects(const CfdCase& c) {
  std::ostringstream s;
  s << "functions\n{\n    forces\n    {\n        type            forces;\n        libs            (forces);\n"
    << "        writeControl    timeStep;\n        writeInterval   1;\n        patches         (body);\n"
    << "        rho             rhoInf;\n        rhoInf          " << n(c.density_kgm3) << ";\n        CofR            "
    << v3(c.body.moment_point_B) << ";\n        log             false;\n    }\n"
    << "    yPlus\n    {\n        type            yPlus;\n        libs            (fieldFunctionObjects);\n"
    << (c.steady() ? "        writeControl    writeTime;\n"
                   : "        writeControl    timeStep;\n        writeInterval   " +
                         std::to_string(std::max(1, unsteadyTiming(c).steps_per_cycle / 4)) + ";\n")
    << "        log             false;\n    }\n"
    << "    residuals\n    {\n        type            solverInfo;\n        libs            (utilityFunctionObjects);\n"
    << "        fields          (U p" << (c.model == FlowModel::k_omega_sst ? " k omega" : "") << ");\n"
    << "        writeResidualFields no;\n    }\n}\n";
  return s.str();
}

double period(const Oscillation& o) { return 1.0 / o.frequency_hz; }
double timeStep(const Oscillation& o) { return period(o) / o.steps_per_cycle; }

std::string controlDict(const CfdCase& c) {
  std::ostringstream s;
  s << foamHeader("dictionary", "controlDict");
  if (c.steady()) {
    s << "application     simpleFoam;\nstartFrom       startTime;\nstartTime       0;\nstopAt          endTime;\n"
      << "endTime         " << c.max_iterations << ";\ndeltaT          1;\nwriteControl    timeStep;\nwriteInterval   "
      << c.max_iterations << ";\n";
  } else {
    const UnsteadyTiming u = unsteadyTiming(c);
    s << "application     pimpleFoam;\nstartFrom       startTime;\nstartTime       0;\nstopAt          endTime;\n"
      << "endTime         " << n(u.cycles * u.period_s) << ";\ndeltaT          " << n(u.dt_s()) << ";\n"
      << "writeControl    runTime;\nwriteInterval   " << n(u.cycles * u.period_s) << ";\n";
  }
  s << "purgeWrite      1;\nwriteFormat     binary;\nwritePrecision  10;\nwriteCompression off;\ntimeFormat      general;\n"
    << "timePrecision   10;\nrunTimeModifiable false;\n\n"
    << functionObjects(c);
  return s.str();
}

std::string fvSchemes(const CfdCase& c) {
  const bool sst = c.model == FlowModel::k_omega_sst;
  std::ostringstream s;
  s << foamHeader("dictionary", "fvSchemes") << "ddtSchemes\n{\n    default         " << (c.steady() ? "steadyState" : "backward")
    << ";\n}\n\ngradSchemes\n{\n    default         Gauss linear;\n    grad(U)         cellLimited Gauss linear 1;\n";
  if (sst) s << "    grad(k)         cellLimited Gauss linear 1;\n    grad(omega)     cellLimited Gauss linear 1;\n";
  s << "}\n\ndivSchemes\n{\n    default         none;\n    div(phi,U)      "
    << (c.steady() ? "bounded Gauss linearUpwindV grad(U)" : "Gauss linearUpwindV grad(U)") << ";\n";
  if (sst)
    s << "    div(phi,k)      " << (c.steady() ? "bounded " : "") << "Gauss upwind;\n    div(phi,omega)  "
      << (c.steady() ? "bounded " : "") << "Gauss upwind;\n";
  s << "    div((nuEff*dev2(T(grad(U))))) Gauss linear;\n}\n\n"
    << "laplacianSchemes\n{\n    default         Gauss linear limited corrected 0.5;\n}\n\n"
    << "interpolationSchemes\n{\n    default         linear;\n}\n\n"
    << "snGradSchemes\n{\n    default         limited corrected 0.5;\n}\n\n"
    << "wallDist\n{\n    method          meshWave;\n}\n";
  return s.str();
}

std::string fvSolution(const CfdCase& c) {
  const bool sst = c.model == FlowModel::k_omega_sst;
  std::ostringstream s;
  s << foamHeader("dictionary", "fvSolution") << "solvers\n{\n"
    << "    p\n    {\n        solver          GAMG;\n        smoother        GaussSeidel;\n        tolerance       1e-7;\n"
    << "        relTol          " << (c.steady() ? "0.05" : "0.01") << ";\n    }\n";
  if (!c.steady())
    s << "    pFinal\n    {\n        $p;\n        relTol          0;\n    }\n"
      << "    \"pcorr.*\"\n    {\n        $p;\n        tolerance       1e-5;\n        relTol          0;\n    }\n";
  const std::string fields = sst ? "(U|k|omega)" : "U";
  s << "    \"" << fields << "\"\n    {\n        solver          smoothSolver;\n        smoother        symGaussSeidel;\n"
    << "        tolerance       1e-8;\n        relTol          " << (c.steady() ? "0.1" : "0.01") << ";\n    }\n";
  if (!c.steady())
    s << "    \"" << (sst ? "(U|k|omega)Final" : "UFinal") << "\"\n    {\n        $U;\n        relTol          0;\n    }\n";
  s << "}\n\n";
  if (c.steady()) {
    s << "SIMPLE\n{\n    nNonOrthogonalCorrectors 1;\n    consistent      yes;\n    residualControl\n    {\n"
      << "        p               1e-5;\n        U               1e-6;\n"
      << (sst ? "        \"(k|omega)\"     1e-6;\n" : "") << "    }\n}\n\n"
      << "relaxationFactors\n{\n    fields\n    {\n        p               1;\n    }\n    equations\n    {\n"
      << "        U               0.9;\n"
      << (sst ? "        k               0.7;\n        omega           0.7;\n" : "") << "    }\n}\n";
  } else {
    s << "PIMPLE\n{\n    nOuterCorrectors 2;\n    nCorrectors     2;\n    nNonOrthogonalCorrectors 1;\n"
      << "    momentumPredictor yes;\n    correctPhi      no;\n    moveMeshOuterCorrectors no;\n}\n\n"
      << "relaxationFactors\n{\n    equations\n    {\n        \".*\"            1;\n    }\n}\n";
  }
  return s.str();
}

std::string transportProperties(const CfdCase& c) {
  return foamHeader("dictionary", "transportProperties") + "transportModel  Newtonian;\n\nnu              " +
         n(c.kinematic_viscosity_m2ps) + ";\n";
}

std::string turbulenceProperties(const CfdCase& c) {
  if (c.model == FlowModel::laminar) return foamHeader("dictionary", "turbulenceProperties") + "simulationType  laminar;\n";
  return foamHeader("dictionary", "turbulenceProperties") +
         "simulationType  RAS;\n\nRAS\n{\n    RASModel        kOmegaSST;\n    turbulence      on;\n    printCoeffs     on;\n}\n";
}

std::string dynamicMeshDict(const CfdCase& c) {
  return foamHeader("dictionary", "dynamicMeshDict") +
         "dynamicFvMesh   dynamicMotionSolverFvMesh;\nmotionSolverLibs (fvMotionSolvers);\nmotionSolver    solidBody;\n\n"
         "solidBodyMotionFunction tabulated6DoFMotion;\n\nCofG            " +
         v3(c.tabulated ? c.tabulated->centre_B : c.body.moment_point_B) + ";\ntimeDataFileName \"<constant>/6DoF.dat\";\n";
}

// The prescribed motion at every time step, one translation or rotation (rigid_motion.hpp).
std::string motionTable(const Oscillation& o) {
  const int steps = static_cast<int>(std::lround(o.cycles * o.steps_per_cycle));
  const double dt = timeStep(o);
  std::vector<MotionSample> rows;
  for (int i = 0; i <= steps + 1; ++i) {  // one entry past the end, for the spline
    MotionSample r;
    r.t_s = i * dt;
    const double q = oscillationDisplacement(o, r.t_s);
    if (o.dof < 3)
      r.translation_m[o.dof] = q;
    else
      r.angles_xyz_deg[o.dof - 3] = q * 180.0 / M_PI;
    rows.push_back(r);
  }
  return tabulated6DoFText(rows);
}

// Inflow turbulence: k = 3/2 (I V)^2, omega = k / (nu_t/nu nu). In still water the stream's
// scale is the oscillation's peak speed.
struct Inflow {
  double k = 0.0, omega = 0.0;
};

Inflow inflow(const CfdCase& c) {
  double V = c.speed_mps();
  if (V == 0.0 && c.oscillation) {
    const Oscillation& o = *c.oscillation;
    const double arm = o.dof < 3 ? 1.0 : 0.5 * c.body.length_m;
    V = o.amplitude * arm * 2.0 * M_PI * o.frequency_hz;
  }
  Inflow in;
  in.k = 1.5 * std::pow(c.turbulence_intensity * V, 2);
  in.omega = in.k / (c.eddy_viscosity_ratio * c.kinematic_viscosity_m2ps);
  if (!(in.k > 0.0)) in.k = 1e-10, in.omega = 1.0;
  return in;
}

std::string fieldFile(const std::string& foam_class, const std::string& name, const std::string& dimensions,
                      const std::string& internal, const std::string& farfield, const std::string& body) {
  return foamHeader(foam_class, name) + "dimensions      " + dimensions + ";\n\ninternalField   " + internal +
         ";\n\nboundaryField\n{\n    farfield\n    {\n" + farfield + "    }\n    body\n    {\n" + body + "    }\n}\n";
}

void addFields(const CfdCase& c, CaseFiles& f) {
  const std::string U = "uniform " + v3(-c.velocity_B);
  const std::string wall = c.steady() ? "        type            noSlip;\n"
                                      : "        type            movingWallVelocity;\n        value           uniform (0 0 0);\n";
  // In a stream, OpenFOAM's freestream conditions (inflow or outflow per face, by the stream's
  // direction); they divide by the stream's speed, so still water gets an open boundary at rest:
  // the water enters at rest, leaves freely, and the pressure is held at 0 (a body oscillating
  // 3 L from it: the dipole's pressure there is (L/3L)^3 ~ 4 % of its value at the body).
  const bool still = c.speed_mps() == 0.0;
  f["0/U"] = fieldFile("volVectorField", "U", "[0 1 -1 0 0 0 0]", U,
                       still ? "        type            inletOutlet;\n        inletValue      uniform (0 0 0);\n        value    "
                               "       uniform (0 0 0);\n"
                             : "        type            freestreamVelocity;\n        freestreamValue " + U +
                                   ";\n        value           " + U + ";\n",
                       wall);
  f["0/p"] = fieldFile("volScalarField", "p", "[0 2 -2 0 0 0 0]", "uniform 0",
                       still ? "        type            fixedValue;\n        value           uniform 0;\n"
                             : "        type            freestreamPressure;\n        freestreamValue uniform 0;\n        value   "
                               "        uniform 0;\n",
                       "        type            zeroGradient;\n");
  if (c.model != FlowModel::k_omega_sst) return;
  const Inflow in = inflow(c);
  const std::string k = "uniform " + n(in.k), w = "uniform " + n(in.omega);
  f["0/k"] =
      fieldFile("volScalarField", "k", "[0 2 -2 0 0 0 0]", k,
                "        type            inletOutlet;\n        inletValue      " + k + ";\n        value           " + k + ";\n",
                "        type            kqRWallFunction;\n        value           " + k + ";\n");
  f["0/omega"] =
      fieldFile("volScalarField", "omega", "[0 0 -1 0 0 0 0]", w,
                "        type            inletOutlet;\n        inletValue      " + w + ";\n        value           " + w + ";\n",
                "        type            omegaWallFunction;\n        value           " + w + ";\n");
  f["0/nut"] = fieldFile("volScalarField", "nut", "[0 2 -1 0 0 0 0]", "uniform 0",
                         "        type            calculated;\n        value           uniform 0;\n",
                         "        type            nutUSpaldingWallFunction;\n        value           uniform 0;\n");
}

}  // namespace

GridSizes gridSizes(const CfdCase& c) {
  GridSizes g;
  g.surface_m = c.body.length_m / (c.grid.surface_cells_per_length * std::pow(c.grid.ratio, c.grid.level - 1));
  g.background_m = g.surface_m * std::pow(2.0, kSurfaceLevel);
  return g;
}

double oscillationDisplacement(const Oscillation& o, double t) {
  const double ramp_s = o.ramp_cycles * period(o);
  double r = 1.0;
  if (t <= 0.0) {
    r = 0.0;
  } else if (t < ramp_s) {
    const double s = t / ramp_s;
    r = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));  // C2 smoothstep: r, r', r'' continuous at both ends
  }
  return r * o.amplitude * std::sin(2.0 * M_PI * o.frequency_hz * t);
}

CaseFiles caseFiles(const CfdCase& c) {
  if (c.body.surface_B.triangles.empty()) throw std::invalid_argument("case " + c.id + ": the body has no surface");
  if (c.oscillation && !(c.oscillation->frequency_hz > 0.0 && c.oscillation->steps_per_cycle > 0 && c.oscillation->cycles > 0.0))
    throw std::invalid_argument("case " + c.id + ": an oscillation needs a frequency, steps per cycle and cycles");
  const GridSizes g = gridSizes(c);
  const Domain d = domainFor(c, g.background_m);
  CaseFiles f;
  f["system/blockMeshDict"] = blockMeshDict(d);
  f["system/surfaceFeatureExtractDict"] = surfaceFeatureExtractDict();
  f["system/snappyHexMeshDict"] = snappyHexMeshDict(c, d, g.background_m);
  f["system/controlDict"] = controlDict(c);
  f["system/fvSchemes"] = fvSchemes(c);
  f["system/fvSolution"] = fvSolution(c);
  f["constant/transportProperties"] = transportProperties(c);
  f["constant/turbulenceProperties"] = turbulenceProperties(c);
  if (c.tabulated && c.tabulated->rows.size() < 2) throw std::invalid_argument("case " + c.id + ": the motion table is empty");
  if (c.oscillation) {
    f["constant/dynamicMeshDict"] = dynamicMeshDict(c);
    f["constant/6DoF.dat"] = motionTable(*c.oscillation);
  } else if (c.tabulated) {
    f["constant/dynamicMeshDict"] = dynamicMeshDict(c);
    f["constant/6DoF.dat"] = tabulated6DoFText(c.tabulated->rows);
  }
  f["constant/triSurface/body.stl"] = stlText(c.body.surface_B, "body");
  addFields(c, f);
  return f;
}

std::string caseHash(const CaseFiles& files) {
  std::string all;
  for (const auto& [path, text] : files) {
    all += path;
    all += '\0';
    all += text;
    all += '\0';
  }
  return io::sha256Hex(all);
}

void writeCaseFiles(const CaseFiles& files, const std::string& dir) {
  for (const auto& [path, text] : files) {
    const fs::path p = fs::path(dir) / path;
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
    if (ec) throw WriteError(p.parent_path().string(), "a folder of an OpenFOAM case", ec.message());
    io::writeFileAtomically(p.string(), text, "an OpenFOAM case file");
  }
}

}  // namespace castor::cfd
