// MJCF export (MuJoCo XML) of a model: the rigid-body tree with its inertias, joint frames and
// axes, gravity, contact-free geoms and sites (include/uvms/io/mjcf_export.hpp says what maps to
// what, and what is left out).
#include "uvms/io/mjcf_export.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "uvms/model/error.hpp"
#include "uvms/version.hpp"

namespace uvms {
namespace {

// shortest text that reads back as the same double
std::string num(double x) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general);
  if (ec != std::errc()) throw std::runtime_error("to_mjcf: cannot format a number");
  std::string s(buf, end);
  return s == "-0" ? "0" : s;
}

std::string vec(const Vec3& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

// an attribute value (names come from model files)
std::string attr(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// text inside an XML comment may not contain "--" nor end in "-" (before "-->")
std::string comment_text(std::string s) {
  for (std::size_t i; (i = s.find("--")) != std::string::npos;) s.replace(i, 2, "- -");
  if (!s.empty() && s.back() == '-') s += ' ';
  return s;
}

// MuJoCo's fullinertia order: xx yy zz xy xz yz
std::string full_inertia(const Mat3& I) {
  return num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + " " + num(I(0, 1)) + " " +
         num(I(0, 2)) + " " + num(I(1, 2));
}

// w x y z of a rotation matrix
std::string quat(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// names of one MJCF kind must be unique
class Names {
 public:
  Names(const Model& model, const char* kind) : model_(model), kind_(kind) {}
  const std::string& add(const std::string& name) {
    if (!used_.insert(name).second) {
      throw InputError(model_.name, 0, "",
                       std::string("MJCF export: the ") + kind_ + " name '" + name +
                           "' is used twice (a generated name collides with a model name)");
    }
    return name;
  }

 private:
  const Model& model_;
  const char* kind_;
  std::set<std::string> used_;
};

class Writer {
 public:
  Writer(const Model& model, const MjcfOptions& options)
      : model_(model),
        options_(options),
        children_(model.nbodies()),
        tip_of_(model.nbodies(), -1),
        joint_names_(model, "joint"),
        site_names_(model, "site") {
    for (int b = 1; b < model.nbodies(); ++b) children_[model.bodies[b].parent].push_back(b);
    for (int a = 0; a < model.narms(); ++a) {
      const Arm& arm = model.arms[a];
      tip_of_[model.joints[arm.first_joint + arm.njoints - 1].body] = a;
    }
  }

  std::string write() {
    const Environment& env = model_.environment;
    const Vec3 g = model_.effects.gravity ? env.gravity : Vec3::Zero();
    comment(
        0,
        model_.name + ": exported by uvms " + kVersion + " (uvms export mjcf).\n" +
            "     World frame = Sigma_I, NED (z down): gravity points along +z. Vehicle frame =\n"
            "     Sigma_0 at its CoM on a free joint: qpos = [r_0; quaternion w x y z; joint\n"
            "     angles], qvel = [CoM velocity in the world frame; angular velocity in the\n"
            "     vehicle frame; joint rates]. Link frames = the link frames at zero angle.\n"
            "     Rigid bodies only: added mass, drag and buoyancy are not exported.");
    out_ << "<mujoco model=\"" << attr(model_.name) << "\">\n";
    out_ << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
    out_ << "  <option timestep=\"" << num(options_.timestep) << "\" integrator=\"RK4\" gravity=\""
         << vec(g) << "\" density=\"" << num(options_.fluid ? env.fluid_density : 0.0)
         << "\" viscosity=\"0\">\n";
    out_ << "    <flag contact=\"disable\"/>\n";
    out_ << "  </option>\n";
    if (!options_.fluid) {
      comment(1,
              "MuJoCo's own fluid model (not eq. 9-12) is off: exporting with the fluid option\n"
              "       (the fluid flag of uvms export mjcf) sets density=\"" +
                  num(env.fluid_density) + "\" here and fluidshape=\"ellipsoid\" on every geom.");
    }
    out_ << "  <default>\n";
    out_ << "    <joint damping=\"0\" armature=\"0\" frictionloss=\"0\" stiffness=\"0\"/>\n";
    out_ << "    <geom contype=\"0\" conaffinity=\"0\""
         << (options_.fluid ? " fluidshape=\"ellipsoid\"" : "") << "/>\n";
    out_ << "    <site rgba=\"1 0.2 0.2 1\"/>\n";
    out_ << "  </default>\n";
    out_ << "  <worldbody>\n";
    write_tree();
    out_ << "  </worldbody>\n";
    out_ << "</mujoco>\n";
    return out_.str();
  }

 private:
  // two spaces per level, up to kMaxIndent levels: a long chain nests as deep as it is long,
  // and full indentation would make the file grow with the square of its length
  static constexpr int kMaxIndent = 16;
  void indent(int depth) { out_ << std::string(2 * std::min(depth, kMaxIndent), ' '); }

  // a comment whose text (which may hold names from the model file) cannot end it early
  void comment(int depth, const std::string& text) {
    indent(depth);
    out_ << "<!-- " << comment_text(text) << " -->\n";
  }

  // the body tree depth first, children in body order, with an explicit stack (no recursion,
  // whose depth would follow the longest chain): each entry is a body and its next child
  void write_tree() {
    std::vector<std::pair<int, std::size_t>> open;
    open.reserve(model_.nbodies());
    open_body(0, 2);
    open.emplace_back(0, 0);
    while (!open.empty()) {
      auto& [b, next] = open.back();
      const int depth = 2 + static_cast<int>(open.size()) - 1;
      if (next < children_[b].size()) {
        const int c = children_[b][next++];
        open_body(c, depth + 1);
        open.emplace_back(c, 0);
      } else {
        indent(depth);
        out_ << "</body>\n";
        open.pop_back();
      }
    }
  }

  // a body's opening tag and everything in it but its child bodies
  void open_body(int b, int depth) {
    const Body& body = model_.bodies[b];
    indent(depth);
    if (b == 0) {
      // Σ_0; the free joint's qpos0 puts it at the origin, level
      out_ << "<body name=\"" << attr(body.name) << "\">\n";
      indent(depth + 1);
      out_ << "<freejoint name=\"" << attr(joint_names_.add(body.name + "_free")) << "\"/>\n";
    } else {
      // the link frame at zero angle: the joint frame, and the hinge through its origin
      const Joint& joint = model_.joints[b - 1];
      out_ << "<body name=\"" << attr(body.name) << "\" pos=\"" << vec(joint.origin_xyz)
           << "\" quat=\"" << quat(joint.origin_R) << "\">\n";
      indent(depth + 1);
      out_ << "<joint name=\"" << attr(joint_names_.add(joint.name))
           << "\" type=\"hinge\" pos=\"0 0 0\" axis=\"" << vec(joint.axis)
           << "\" limited=\"false\"/>\n";
    }
    // mass, CoM and inertia about the CoM, in the body frame
    indent(depth + 1);
    out_ << "<inertial pos=\"" << vec(body.com) << "\" mass=\"" << num(body.mass)
         << "\" fullinertia=\"" << full_inertia(body.inertia) << "\"/>\n";
    // geometry: the drag model's box or cylinder
    indent(depth + 1);
    if (body.shape == Shape::kBox) {
      out_ << "<geom name=\"" << attr(body.name) << "\" type=\"box\" size=\"" << vec(0.5 * body.box)
           << "\" rgba=\"0.9 0.75 0.2 0.4\"/>\n";
    } else {
      out_ << "<geom name=\"" << attr(body.name) << "\" type=\"cylinder\" fromto=\"0 0 0 "
           << vec(body.tip) << "\" size=\"" << num(0.5 * body.diameter)
           << "\" rgba=\"0.6 0.6 0.65 1\"/>\n";
    }
    // sites: thrusters on the vehicle (z axis along the thrust), end-tips on the last links
    if (b == 0) {
      for (const Thruster& t : model_.thrusters) {
        indent(depth + 1);
        out_ << "<site name=\"" << attr(site_names_.add("thruster_" + t.name)) << "\" pos=\""
             << vec(t.position) << "\" zaxis=\"" << vec(t.direction)
             << "\" type=\"cylinder\" size=\"0.03 0.02\"/>\n";
      }
    }
    if (tip_of_[b] >= 0) {
      indent(depth + 1);
      out_ << "<site name=\"" << attr(site_names_.add("tip_" + model_.arms[tip_of_[b]].name))
           << "\" pos=\"" << vec(body.tip) << "\" size=\"0.01\"/>\n";
    }
  }

  const Model& model_;
  const MjcfOptions& options_;
  std::vector<std::vector<int>> children_;
  std::vector<int> tip_of_;  // arm whose end-tip is on the body, or -1
  Names joint_names_, site_names_;
  std::ostringstream out_;
};

}  // namespace

std::string to_mjcf(const Model& model, const MjcfOptions& options) {
  if (!(options.timestep > 0.0)) throw std::invalid_argument("to_mjcf: timestep must be > 0");
  validate(model);
  return Writer(model, options).write();
}

}  // namespace uvms
