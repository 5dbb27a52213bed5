// The two depth backends must agree pixel for pixel: the Embree ray caster (exact ray-triangle
// tests at pixel centres) and the OSMesa rasteriser, on the cameras the view sphere produces.
//
// Tolerances, and why:
// - Where both hit the same surface they compute the same quantity, the depth of the triangle's
//   plane at the pixel centre, in float arithmetic. The rasteriser adds 24-bit depth
//   quantisation (< 0.1 µm over the tight near..far range of viewCamera) and snaps vertices to
//   1/256 pixel, which matters only on surfaces seen at a grazing angle, where depth changes by
//   centimetres per pixel. Measured: about 1 µm on the box and torus, up to 20 µm on grazing
//   parts of the YCB mug. Allowed: kDepthTolM = 0.1 mm, which still catches any half-pixel
//   shift, mirror or projection error.
// - Pixels whose centre lies (almost) on an edge may differ: the rasteriser snaps vertices and
//   applies the top-left tie rule, the ray caster its own float edge tests at the exact pixel
//   centre. On the outer silhouette that flips hit/miss; on an occluding edge inside the object
//   it picks the front or the back surface. Such a pixel is accepted only if it is an edge pixel
//   of the Embree image (its 3x3 neighbourhood holds both hits and misses, or spans the OSMesa
//   depth), and there may be at most kMaxEdgeFraction = 1 % of them among the hit pixels.
//   Measured: at most 0.05 % in any view.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/mesh/object_model.h"
#include "core/render/depth_renderer.h"
#include "core/geometry/view_sphere.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

constexpr double kDepthTolM = 1e-4;
constexpr double kMaxEdgeFraction = 0.01;

struct Agreement {
  size_t hits = 0;               // pixels hit by either backend
  size_t edgeMismatches = 0;     // accepted edge disagreements (hit/miss or front/back surface)
  size_t badPixels = 0;          // disagreements that no edge explains
  double maxDiffInterior = 0;    // |depth difference| where both hit, no miss in the 3x3 block
  double maxDiffSilhouette = 0;  // the same on pixels next to the background (grazing surfaces)
};

Agreement compare(const DepthImage& e, const DepthImage& o) {
  Agreement a;
  const int w = e.camera.width, h = e.camera.height;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const bool he = e.hit(u, v), ho = o.hit(u, v);
      if (!he && !ho) continue;
      ++a.hits;
      // The Embree 3x3 neighbourhood: does it hold hits and misses, and which depths does it span?
      bool hitNear = false, missNear = false;
      double lo = 1e30, hi = 0;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= w || vv >= h || !e.hit(uu, vv)) {
            missNear = true;
            continue;
          }
          hitNear = true;
          lo = std::min(lo, double{e.at(uu, vv)});
          hi = std::max(hi, double{e.at(uu, vv)});
        }
      }
      const double zo = o.at(u, v), diff = std::abs(double{e.at(u, v)} - zo);
      if (he && ho && diff <= kDepthTolM) {
        double& worst = missNear ? a.maxDiffSilhouette : a.maxDiffInterior;
        worst = std::max(worst, diff);
        continue;
      }
      // hit/miss: a silhouette pixel; both hit: an occluding edge where the rasteriser saw the
      // surface the ray caster sees at a neighbouring pixel centre.
      const bool explained =
          he != ho ? hitNear && missNear : zo >= lo - kDepthTolM && zo <= hi + kDepthTolM;
      ++(explained ? a.edgeMismatches : a.badPixels);
    }
  }
  return a;
}

// Keeps both images (and a map of where they differ) for a person to look at.
void saveForInspection(const DepthImage& e, const DepthImage& o, const std::string& name) {
  const std::string base = test::outputDir() + "/agreement_" + name;
  saveDepthPng(e, base + "_embree.png");
  saveDepthPng(o, base + "_osmesa.png");
  DepthImage diff = e;
  for (size_t i = 0; i < diff.depth.size(); ++i) {
    const bool differ = (e.depth[i] > 0) != (o.depth[i] > 0) ||
                        std::abs(double{e.depth[i]} - double{o.depth[i]}) > kDepthTolM;
    diff.depth[i] = differ ? 1.0f : 0.0f;
  }
  saveDepthPng(diff, base + "_differ.png");
  std::cout << "wrote " << base << "_{embree,osmesa,differ}.png\n";
}

std::vector<ViewDirection> testViews() {
  std::vector<ViewDirection> dirs;
  for (const double lat : {0.0, 20.0, 45.0, 70.0, 88.0, 90.0}) {
    for (const double lon : {0.0, 50.0, 135.0, 230.0, 315.0}) dirs.push_back({lat, lon});
  }
  return dirs;
}

void expectAgreement(const TriangleMesh& mesh, const std::string& name) {
  auto embree = makeEmbreeRenderer(mesh);
  auto osmesa = makeOSMesaRenderer(mesh);
  double maxInterior = 0, maxSilhouette = 0, worstEdgeFraction = 0, msEmbree = 0, msOSMesa = 0;
  size_t edges = 0, hits = 0;
  for (const ViewDirection& dir : testViews()) {
    const Camera cam = viewCamera(mesh.bounds(), dir, {});
    const auto t0 = std::chrono::steady_clock::now();
    const DepthImage e = embree->render(cam);
    const auto t1 = std::chrono::steady_clock::now();
    const DepthImage o = osmesa->render(cam);
    const auto t2 = std::chrono::steady_clock::now();
    msEmbree += std::chrono::duration<double, std::milli>(t1 - t0).count();
    msOSMesa += std::chrono::duration<double, std::milli>(t2 - t1).count();

    const Agreement a = compare(e, o);
    std::ostringstream view;
    view << name << "_lat" << dir.latDeg << "_lon" << dir.lonDeg;
    const double edgeFraction =
        a.hits ? static_cast<double>(a.edgeMismatches) / static_cast<double>(a.hits) : 0.0;
    EXPECT_GT(e.hitCount(), 100u) << view.str() << ": the object should fill part of the view";
    EXPECT_EQ(a.badPixels, 0u) << view.str() << ": pixels that disagree away from any edge";
    EXPECT_LE(edgeFraction, kMaxEdgeFraction) << view.str() << ": too many edge disagreements";
    if (a.badPixels > 0 || edgeFraction > kMaxEdgeFraction) saveForInspection(e, o, view.str());
    maxInterior = std::max(maxInterior, a.maxDiffInterior);
    maxSilhouette = std::max(maxSilhouette, a.maxDiffSilhouette);
    worstEdgeFraction = std::max(worstEdgeFraction, edgeFraction);
    edges += a.edgeMismatches;
    hits += a.hits;
  }
  const double n = static_cast<double>(testViews().size());
  std::cout << name << ": max depth difference " << maxInterior * 1e6 << " um inside, "
            << maxSilhouette * 1e6 << " um next to the background; edge disagreements " << edges
            << " of " << hits << " hit pixels ("
            << 100.0 * static_cast<double>(edges) / static_cast<double>(hits) << " %, worst view "
            << 100.0 * worstEdgeFraction << " %); ms per 128x128 view: embree " << msEmbree / n
            << ", osmesa " << msOSMesa / n << "\n";
}

// A torus tilted by 30 degrees, with every third triangle wound the other way: curved, sees
// itself through the hole at some views (occluding edges inside the object), and would show
// holes if the rasteriser culled faces by winding.
TriangleMesh tiltedTorus() {
  constexpr int nu = 64, nv = 24;
  constexpr double bigR = 0.05, smallR = 0.018;
  TriangleMesh m;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double th = 2 * M_PI * i / nu, ph = 2 * M_PI * j / nv;
      m.vertices.emplace_back((bigR + smallR * std::cos(ph)) * std::cos(th),
                              (bigR + smallR * std::cos(ph)) * std::sin(th), smallR * std::sin(ph));
    }
  }
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const int a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                d = i * nv + (j + 1) % nv;
      m.triangles.emplace_back(a, b, c);
      m.triangles.emplace_back(a, c, d);
    }
  }
  for (size_t k = 0; k < m.triangles.size(); k += 3)
    std::swap(m.triangles[k][1], m.triangles[k][2]);
  Eigen::Isometry3d tilt = Eigen::Isometry3d::Identity();
  tilt.linear() = Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  tilt.translation() = Eigen::Vector3d(0, 0, 0.05);
  m.transform(tilt);
  return m;
}

TEST(RendererAgreement, Box) {
  expectAgreement(test::boxMesh({-0.04, -0.03, 0.0}, {0.04, 0.03, 0.12}), "box");
}

TEST(RendererAgreement, TiltedTorus) { expectAgreement(tiltedTorus(), "torus"); }

TEST(RendererAgreement, BundledMug) {
  if (!std::filesystem::exists(std::filesystem::path(test::modelsDir()) / "objects" /
                               "ycb_025_mug")) {
    GTEST_SKIP() << "models/objects/ycb_025_mug is not bundled yet";
  }
  expectAgreement(loadObject("ycb_025_mug", test::modelsDir()).mesh, "mug");
}

}  // namespace
}  // namespace semgrasp
