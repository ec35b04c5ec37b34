#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <vn/error.hpp>
#include <vn/params.hpp>
#include <vn/uav/world_file.hpp>

namespace vn::uav {
namespace {

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    const YAML::Mark mark = node.Mark();
    const std::string line = mark.is_null() ? "" : ", line " + std::to_string(mark.line + 1);
    throw vn::Error("world file " + file_.string() + line + ": " + message);
  }

  void only_keys(const YAML::Node& map, const std::vector<std::string>& known, const std::string& what) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      const std::string close = vn::closest_match(key, known);
      std::string all;
      for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
      fail(entry.first, what + " has no key '" + key + "'" +
                            (close.empty() ? "; its keys are: " + all : "; did you mean '" + close + "'?"));
    }
  }

  double number(const YAML::Node& node, const std::string& what) const {
    double x = 0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, x) || !std::isfinite(x)) {
      fail(node, what + " must be a number");
    }
    return x;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> numbers(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || node.size() != N) {
      fail(node, what + " must be a list of " + std::to_string(N) + " numbers, e.g. " +
                     (N == 2 ? "[200, 200]" : "[10, 0, -5]"));
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = number(node[i], what);
    return v;
  }

  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& what) const {
    const YAML::Node value = map[key];
    if (!value) fail(map, what + " needs '" + key + "'");
    return value;
  }

  Shape shape(const YAML::Node& node, const std::string& what) const {
    const std::string name = node.IsScalar() ? node.Scalar() : "";
    for (Shape s : {Shape::box, Shape::cylinder, Shape::sphere, Shape::cone})
      if (to_string(s) == name) return s;
    fail(node, what + ": shape must be one of box, cylinder, sphere, cone");
  }

  Body body(const YAML::Node& node, std::size_t index) const {
    const std::string what = "body " + std::to_string(index + 1);
    if (!node.IsMap()) fail(node, what + " must be a map, e.g. {shape: box, position: [0, 0, -1], size: [2, 2, 2]}");
    only_keys(node, {"shape", "kind", "position", "size", "yaw", "colour", "path"}, what);
    Body b;
    b.shape = shape(required(node, "shape", what), what);
    if (node["kind"]) b.kind = node["kind"].Scalar();
    b.size = numbers<3>(required(node, "size", what), what + " size");
    if ((b.size.array() <= 0).any()) fail(node["size"], what + " size must be positive");
    if (b.shape == Shape::sphere && !(b.size.x() == b.size.y() && b.size.y() == b.size.z())) {
      fail(node["size"], what + ": a sphere's size is its diameter three times, e.g. [4, 4, 4]");
    }
    if ((b.shape == Shape::cylinder || b.shape == Shape::cone) && b.size.x() != b.size.y()) {
      fail(node["size"],
           what + ": a " + std::string(to_string(b.shape)) + "'s size is [diameter, diameter, height], e.g. [1, 1, 4]");
    }
    if (node["yaw"]) b.pose.yaw = number(node["yaw"], what + " yaw");
    b.colour = class_colour(b.kind);
    if (node["colour"]) {
      const Eigen::Vector3d c = numbers<3>(node["colour"], what + " colour");
      if ((c.array() < 0).any() || (c.array() > 1).any())
        fail(node["colour"], what + " colour entries must lie in [0, 1]");
      b.colour = c.cast<float>();
    }
    if (node["path"]) {
      const YAML::Node path = node["path"];
      const std::string path_what = what + " path";
      if (!path.IsMap()) fail(path, path_what + " must be a map: {speed: 2, waypoints: [[0, 0, -1], [10, 0, -1]]}");
      only_keys(path, {"speed", "waypoints"}, path_what);
      b.path.speed = number(required(path, "speed", path_what), path_what + " speed");
      const YAML::Node points = required(path, "waypoints", path_what);
      if (!points.IsSequence() || points.size() < 2) fail(points, path_what + " needs at least two waypoints");
      for (const auto& p : points) b.path.waypoints.push_back(numbers<3>(p, path_what + " waypoint"));
      if (b.path.speed <= 0) fail(path["speed"], path_what + " speed must be positive (m/s)");
      if (node["position"]) fail(node["position"], what + " moves along its path: give it no position");
      b.pose.position = b.path.waypoints.front();
    } else {
      b.pose.position = numbers<3>(required(node, "position", what), what + " position");
    }
    return b;
  }

  World world() const {
    YAML::Node loaded;
    // A folder opens as a file would and fails at the first read with the C++ library's
    // words (basic_filebuf::underflow), which name neither the file nor the problem.
    // A device (/dev/zero) would be read for ever.
    if (std::error_code ec; std::filesystem::exists(file_, ec) && !std::filesystem::is_regular_file(file_, ec)) {
      throw vn::Error("world file " + file_.string() +
                      (std::filesystem::is_directory(file_, ec) ? " is a folder, not a file"
                                                                : " is not a regular file (a device or a pipe?)") +
                      "; name the world's YAML file");
    }
    try {
      loaded = YAML::LoadFile(file_.string());
    } catch (const YAML::BadFile&) {
      throw vn::Error("world file " + file_.string() +
                      " could not be opened; check the path (relative paths are "
                      "relative to the folder vnhost runs in)");
    } catch (const YAML::Exception& e) {
      throw vn::Error("world file " + file_.string() + " is not valid YAML: " + e.what());
    }
    const YAML::Node& root = loaded;
    if (!root.IsMap()) fail(root, "a world file is a map with size, start, destination and bodies");
    only_keys(root, {"size", "start", "destination", "start_yaw", "bodies"}, "a world");
    World w;
    w.size = numbers<2>(required(root, "size", "a world"), "size");
    if ((w.size.array() <= 0).any()) fail(root["size"], "size must be positive");
    w.start = numbers<3>(required(root, "start", "a world"), "start");
    w.destination = numbers<3>(required(root, "destination", "a world"), "destination");
    if (!w.contains(w.start)) fail(root["start"], "start lies outside the world's size");
    if (!w.contains(w.destination)) fail(root["destination"], "destination lies outside the world's size");
    w.start_yaw = root["start_yaw"] ? number(root["start_yaw"], "start_yaw") : heading(w.start, w.destination);
    if (root["bodies"]) {
      const YAML::Node bodies = root["bodies"];
      if (!bodies.IsSequence()) fail(bodies, "bodies must be a list");
      for (std::size_t i = 0; i < bodies.size(); ++i) w.bodies.push_back(body(bodies[i], i));
    }
    return w;
  }

 private:
  std::filesystem::path file_;
};

// The shortest text that reads back as exactly `x`.
std::string exact(double x) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  return {text, end};
}

template <class Vector>
void emit(YAML::Emitter& out, const Vector& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << exact(static_cast<double>(v[i]));
  out << YAML::EndSeq;
}

}  // namespace

World read_world(const std::filesystem::path& file) { return Reader(file).world(); }

void write_world(const World& world, const std::filesystem::path& file) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "size" << YAML::Value;
  emit(out, world.size);
  out << YAML::Key << "start" << YAML::Value;
  emit(out, world.start);
  out << YAML::Key << "destination" << YAML::Value;
  emit(out, world.destination);
  out << YAML::Key << "start_yaw" << YAML::Value << exact(world.start_yaw);
  out << YAML::Key << "bodies" << YAML::Value << YAML::BeginSeq;
  for (const Body& b : world.bodies) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "shape" << YAML::Value << std::string(to_string(b.shape));
    out << YAML::Key << "kind" << YAML::Value << b.kind;
    if (!b.moving()) {
      out << YAML::Key << "position" << YAML::Value;
      emit(out, b.pose.position);
    }
    out << YAML::Key << "size" << YAML::Value;
    emit(out, b.size);
    if (b.pose.yaw != 0) out << YAML::Key << "yaw" << YAML::Value << exact(b.pose.yaw);
    if (b.colour != class_colour(b.kind)) {
      out << YAML::Key << "colour" << YAML::Value;
      emit(out, b.colour);
    }
    if (b.moving()) {
      out << YAML::Key << "path" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "speed" << YAML::Value << exact(b.path.speed);
      out << YAML::Key << "waypoints" << YAML::Value << YAML::BeginSeq;
      for (const auto& p : b.path.waypoints) emit(out, p);
      out << YAML::EndSeq << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  std::ofstream stream(file);
  stream << out.c_str() << '\n';
  if (!stream) throw vn::Error("could not write the world file " + file.string() + "; check that its folder exists");
}

}  // namespace vn::uav
