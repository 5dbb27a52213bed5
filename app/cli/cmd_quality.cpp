// semgrasp quality: epsilon and volume of the grasp wrench space of contacts read from JSON.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/quality/grasp_quality.h"

namespace semgrasp::cli {
namespace {
using nlohmann::json;

struct QualityInput {
  std::vector<WrenchContact> contacts;
  Eigen::Vector3d centerOfMass;
  double maxRadius = 0;
  QualityParams params;
  std::string units;
};

// Reads one key of the input, naming it in the error.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& problem) const { throw FileError(path_, problem); }

  const json& at(const json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) fail("missing key \"" + where + key + "\"");
    return j.at(key);
  }
  double number(const json& j, const std::string& what) const {
    if (!j.is_number()) fail(what + ": expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(what + ": not finite");
    return v;
  }
  Eigen::Vector3d vec3(const json& j, const std::string& what) const {
    if (!j.is_array() || j.size() != 3) fail(what + ": expected an array of 3 numbers");
    return {number(j[0], what), number(j[1], what), number(j[2], what)};
  }

 private:
  std::string path_;
};

QualityInput readInput(const std::string& path) {
  const std::string text = readFileBytes(path);
  const json j = json::parse(text, nullptr, false);
  const Reader r(path);
  if (j.is_discarded()) r.fail("not valid JSON");
  if (!j.is_object()) r.fail("expected a JSON object");
  QualityInput in;
  const json& units = r.at(j, "units", "");
  in.units = units.is_string() ? units.get<std::string>() : "";
  if (in.units != "m" && in.units != "mm") r.fail("\"units\" must be \"m\" or \"mm\"");
  const double scale = in.units == "mm" ? 1e-3 : 1.0;  // lengths to metres (epsilon is scale-free)
  in.centerOfMass = scale * r.vec3(r.at(j, "center_of_mass", ""), "center_of_mass");
  in.maxRadius = scale * r.number(r.at(j, "max_radius", ""), "max_radius");
  if (j.contains("friction_edges")) {
    const double e = r.number(j.at("friction_edges"), "friction_edges");
    // At most 32: the hull's volume costs steeply more per edge (3 soft contacts took 0.4 s with
    // 32 edges, 6.6 s with 64 and 34 s with 88; found by fuzz_contacts).
    if (e != std::floor(e) || e < 3 || e > 32) r.fail("friction_edges: expected a whole number from 3 to 32");
    in.params.frictionEdges = static_cast<int>(e);
  }
  if (j.contains("soft_finger")) {
    if (!j.at("soft_finger").is_boolean()) r.fail("soft_finger: expected true or false");
    in.params.softFinger = j.at("soft_finger").get<bool>();
  }
  if (j.contains("torsional_friction")) in.params.torsionalFriction = scale * r.number(j.at("torsional_friction"), "torsional_friction");
  const double defaultFriction = j.contains("friction") ? r.number(j.at("friction"), "friction") : 0.5;
  const json& contacts = r.at(j, "contacts", "");
  if (!contacts.is_array()) r.fail("contacts: expected an array");
  for (size_t i = 0; i < contacts.size(); ++i) {
    const std::string where = "contacts[" + std::to_string(i) + "].";
    const json& c = contacts[i];
    WrenchContact k;
    k.position = scale * r.vec3(r.at(c, "position", where), where + "position");
    k.normal = r.vec3(r.at(c, "normal", where), where + "normal");
    k.friction = c.contains("friction") ? r.number(c.at("friction"), where + "friction") : defaultFriction;
    in.contacts.push_back(k);
  }
  return in;
}

int run(const Args& args) {
  const std::string path = args.required("contacts");
  QualityInput in = readInput(path);
  in.params.computeVolume = !args.flag("no-volume");
  GraspQuality q;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    q = evaluateGraspQuality(in.contacts, in.centerOfMass, in.maxRadius, in.params);
  } catch (const InvalidArgument& e) {
    throw FileError(path, e.what());  // bad values in the file, not bad usage
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%zu contacts, %d edges, %s fingers (%s)\n", in.contacts.size(), in.params.frictionEdges,
              in.params.softFinger ? "soft" : "hard", path.c_str());
  std::printf("  epsilon        %.6g\n", q.epsilon);
  if (in.params.computeVolume) std::printf("  volume         %.6g\n", q.volume);
  std::printf("  force closure  %s\n  wrenches       %d\n  time           %.3f ms\n", q.forceClosure ? "yes" : "no",
              q.wrenchCount, seconds * 1e3);
  if (!q.reason.empty()) std::printf("  reason         %s\n", q.reason.c_str());
  if (args.has("json")) {
    writeJson(args.str("json"), {{"contacts_file", path},
                                 {"contacts", in.contacts.size()},
                                 {"units", in.units},
                                 {"friction_edges", in.params.frictionEdges},
                                 {"soft_finger", in.params.softFinger},
                                 {"torsional_friction_m", in.params.torsionalFriction},
                                 {"compute_volume", in.params.computeVolume},
                                 {"epsilon", q.epsilon},
                                 {"volume", q.volume},
                                 {"force_closure", q.forceClosure},
                                 {"reason", q.reason},
                                 {"wrenches", q.wrenchCount},
                                 {"seconds", seconds}});
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "quality", "epsilon and volume of the grasp wrench space of a set of contacts",
    {{Options{{"contacts", "FILE.json", "", "the contact set (format above)", true},
              {"json", "OUT", "", "write the result as JSON"},
              {"no-volume", "", "", "skip the hull volume"}}}},
    "FILE.json: {\"units\": \"m\" (or \"mm\"), \"center_of_mass\": [x,y,z], \"max_radius\": r,\n"
    "            \"contacts\": [{\"position\": [x,y,z], \"normal\": [x,y,z], \"friction\": mu}, ...],\n"
    "            optional \"friction_edges\": 8 (3 to 32), \"friction\": 0.5 (default per contact),\n"
    "            \"soft_finger\": false, \"torsional_friction\": 0 (a length)}\n"
    "Normals point into the object. max_radius: largest centre-of-mass-to-vertex distance.\n"
    "--no-volume skips the hull volume (most of the time).",
    run});

}  // namespace
}  // namespace semgrasp::cli
