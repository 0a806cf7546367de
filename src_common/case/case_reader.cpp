// casedef: constants, mk configuration, geometry commands, motion, initial velocities.
// The execution section is read in case_parameters.cpp.
#include "case/case_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "case/case_xml.h"

namespace fsph {
namespace {
using casexml::XmlContext;

const char* kCommandsAllowed =
    "setmkfluid, setmkbound, setmkvoid, setdrawmode, setshapemode, shapeout, drawbox, drawcylinder, "
    "drawsphere, fillbox, move, rotate, rotateline, scale, matrixreset";
const char* kBoxfillAllowed = "solid, all, bottom, top, left, right, front, back (combined with | or ^)";
const char* kFaces[6] = {"bottom", "top", "left", "right", "front", "back"};

std::string case_name(const std::string& path) {
  const auto slash = path.find_last_of("/\\");
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  auto ends = [&](const std::string& s) {
    return base.size() >= s.size() && base.compare(base.size() - s.size(), s.size(), s) == 0;
  };
  if (ends("_Def.xml")) base.resize(base.size() - 8);
  else if (ends(".xml")) base.resize(base.size() - 4);
  return base;
}

std::string text_of(const pugi::xml_node& n) { return casexml::trim(n.text().get()); }

class Reader {
 public:
  Reader(const XmlContext& x, CaseDef& c) : x_(x), c_(c) {}
  void read(const pugi::xml_node& root);

 private:
  void warn(const pugi::xml_node& n, const std::string& msg) {
    c_.warnings.push_back(x_.file() + ":" + std::to_string(x_.line(n)) + ": " + msg);
  }
  double positive(const pugi::xml_node& n, const char* attr, const std::string& what) {
    const double v = x_.num(n, attr);
    if (!(v > 0)) x_.fail(n, attr, what + " must be > 0 (got " + x_.str(n, attr) + ")", "a number > 0");
    return v;
  }
  void constants(const pugi::xml_node& n);
  AutoValue auto_value(const pugi::xml_node& n);
  void mkconfig(const pugi::xml_node& n);
  void geometry(const pugi::xml_node& n);
  void command(const pugi::xml_node& n);
  void box_geometry(const pugi::xml_node& n, DrawCommand& d);
  std::vector<std::string> boxfill(const pugi::xml_node& n);
  void check_children(const pugi::xml_node& n, std::initializer_list<const char*> allowed);
  void motion(const pugi::xml_node& n);
  void initials(const pugi::xml_node& n);

  const XmlContext& x_;
  CaseDef& c_;
};

void Reader::read(const pugi::xml_node& root) {
  if (std::string(root.name()) != "case") x_.fail(root, "", "the root element must be <case>", "case");
  auto casedef = x_.required_child(root, "casedef", "<casedef> with <geometry>");
  if (auto n = x_.child(casedef, "mkconfig")) mkconfig(n);
  if (auto n = x_.child(casedef, "constantsdef")) constants(n);
  geometry(x_.required_child(casedef, "geometry", "<geometry> with <definition> and <commands>"));
  if (auto n = x_.child(casedef, "motion")) motion(n);
  if (auto n = x_.child(casedef, "initials")) initials(n);
  for (auto n : x_.children(casedef)) {
    const std::string name = n.name();
    if (name == "mkconfig" || name == "constantsdef" || name == "geometry" || name == "motion" || name == "initials")
      continue;
    if (name == "floatings") x_.fail(n, "", "floating bodies are not supported", "constantsdef, mkconfig, geometry, motion, initials");
    warn(n, "<" + name + "> in <casedef> is not used here and is ignored");
  }
  if (auto n = x_.child(root, "execution")) casexml::read_execution(x_, n, c_);
  for (auto n : x_.children(root))
    if (std::string(n.name()) != "casedef" && std::string(n.name()) != "execution")
      warn(n, "<" + std::string(n.name()) + "> in <case> is ignored");

  // References to mk numbers that nothing draws are harmless but almost surely a mistake.
  std::set<int> bounds, fluids;
  for (const auto& d : c_.commands) {
    if (d.op == DrawCommand::Op::setmkbound) bounds.insert(d.mk);
    if (d.op == DrawCommand::Op::setmkfluid) fluids.insert(d.mk);
  }
  for (const auto& m : c_.motions)
    if (!bounds.count(m.ref_mk))
      c_.warnings.push_back(x_.file() + ": motion objreal ref=" + std::to_string(m.ref_mk) +
                            " refers to a boundary mk that no setmkbound draws");
  for (const auto& v : c_.initials)
    if (!fluids.count(v.mkfluid))
      c_.warnings.push_back(x_.file() + ": initial velocity mkfluid=" + std::to_string(v.mkfluid) +
                            " refers to a fluid mk that no setmkfluid draws");
}

AutoValue Reader::auto_value(const pugi::xml_node& n) {
  AutoValue v;
  v.automatic = x_.has(n, "auto") ? x_.boolean_or(n, "auto", true) : !x_.has(n, "value");
  if (v.automatic) {
    v.value = x_.num_or(n, "value", 0);
  } else {
    v.value = x_.num(n, "value");
    if (!(v.value > 0))
      x_.fail(n, "value", std::string(n.name()) + " must be > 0 when auto=\"false\"", "a number > 0, or auto=\"true\"");
  }
  return v;
}

void Reader::constants(const pugi::xml_node& cd) {
  Constants& k = c_.constants;
  for (auto n : x_.children(cd)) {
    const std::string name = n.name();
    k.lines[name] = x_.line(n);
    if (name == "lattice") {
      for (const char* a : {"bound", "fluid"}) {
        const int v = x_.integer_or(n, a, 1);
        if (v != 1 && v != 2) x_.fail(n, a, "lattice must be 1 or 2", "1 (cubic), 2 (body-centred)");
        (a[0] == 'b' ? k.lattice_bound : k.lattice_fluid) = v;
      }
    } else if (name == "gravity") {
      k.gravity = x_.vec(n);
      if (!vfinite(k.gravity)) x_.fail(n, "", "gravity must be finite", "finite numbers");
    } else if (name == "rhop0") {
      k.rhop0 = positive(n, "value", "rhop0");
    } else if (name == "rhopgradient") {
      k.rhopgradient = x_.integer(n, "value");
      if (k.rhopgradient < 1 || k.rhopgradient > 3)
        x_.fail(n, "value", "rhopgradient is out of range",
                "1 (uniform rhop0), 2 (hydrostatic water column), 3 (hydrostatic from max height)");
    } else if (name == "hswl") { k.hswl = auto_value(n);
    } else if (name == "speedsystem") { k.speedsystem = auto_value(n);
    } else if (name == "speedsound") { k.speedsound = auto_value(n);
    } else if (name == "h") { k.h = auto_value(n);
    } else if (name == "b") { k.b = auto_value(n);
    } else if (name == "massbound") { k.massbound = auto_value(n);
    } else if (name == "massfluid") { k.massfluid = auto_value(n);
    } else if (name == "gamma") { k.gamma = positive(n, "value", "gamma");
    } else if (name == "coefsound") { k.coefsound = positive(n, "value", "coefsound");
    } else if (name == "coefh") { k.coefh = positive(n, "value", "coefh");
    } else if (name == "hdp") { k.hdp = positive(n, "value", "hdp");
    } else if (name == "cflnumber") {
      k.cflnumber = x_.num(n, "value");
      if (!(k.cflnumber > 0 && k.cflnumber <= 1)) x_.fail(n, "value", "cflnumber is out of range", "0 < cflnumber <= 1");
    } else {
      warn(n, "<" + name + "> in <constantsdef> is unknown and ignored");
    }
  }
}

void Reader::mkconfig(const pugi::xml_node& n) {
  c_.mk_boundcount = x_.integer_or(n, "boundcount", c_.mk_boundcount);
  c_.mk_fluidcount = x_.integer_or(n, "fluidcount", c_.mk_fluidcount);
  if (c_.mk_boundcount < 0) x_.fail(n, "boundcount", "must be >= 0", "an integer >= 0");
  if (c_.mk_fluidcount < 0) x_.fail(n, "fluidcount", "must be >= 0", "an integer >= 0");
  for (auto ch : x_.children(n)) warn(ch, "<" + std::string(ch.name()) + "> has no effect here");
}

void Reader::geometry(const pugi::xml_node& g) {
  for (auto n : x_.children(g)) {
    const std::string name = n.name();
    if (name != "definition" && name != "commands")
      x_.fail(n, "", "<" + name + "> in <geometry> is not supported", "definition, commands");
  }
  auto def = x_.required_child(g, "definition", "<definition dp=...> with <pointmin> and <pointmax>");
  if (!x_.has(def, "dp")) x_.fail(def, "dp", "missing required attribute", "a number > 0 (metres)");
  c_.dp = x_.num(def, "dp");
  c_.dp_line = x_.line(def);
  if (!(c_.dp > 0)) x_.fail(def, "dp", "dp must be > 0", "a number > 0 (metres)");
  auto pmin = x_.required_child(def, "pointmin", "<pointmin x= y= z=/>");
  auto pmax = x_.required_child(def, "pointmax", "<pointmax x= y= z=/>");
  c_.pointmin = x_.vec(pmin);
  c_.pointmax = x_.vec(pmax);
  // GenCase anchors the lattice at pointmin when no pointref is given (its GenCase outputs
  // only reproduce that way, e.g. the 3-D dam break at dp 0.0272).
  auto pref = x_.child(def, "pointref");
  c_.pointref = pref ? x_.vec(pref) : c_.pointmin;
  const double mn[3] = {c_.pointmin.x, c_.pointmin.y, c_.pointmin.z};
  const double mx[3] = {c_.pointmax.x, c_.pointmax.y, c_.pointmax.z};
  for (int a = 0; a < 3; ++a)
    if (!(mx[a] >= mn[a]))
      x_.fail(pmax, std::string(1, char('x' + a)), "pointmax is below pointmin", "pointmax >= pointmin on every axis");
  c_.two_d = (c_.pointmin.y == c_.pointmax.y);

  auto cmds = x_.required_child(g, "commands", "<commands><mainlist>...</mainlist></commands>");
  for (auto n : x_.children(cmds))
    if (std::string(n.name()) != "mainlist" && std::string(n.name()) != "list")
      warn(n, "<" + std::string(n.name()) + "> in <commands> is ignored");
  auto main = x_.required_child(cmds, "mainlist", "<mainlist> with drawing commands");
  for (auto n : x_.children(main)) command(n);
}

void Reader::check_children(const pugi::xml_node& n, std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  for (auto ch : x_.children(n)) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || std::string(ch.name()) == a;
    if (!ok) x_.fail(ch, "", "<" + std::string(ch.name()) + "> is not supported inside <" + n.name() + ">", list);
  }
  if (x_.has(n, "mask")) x_.fail(n, "mask", "face masks are not supported", "the shape without mask");
}

std::vector<std::string> Reader::boxfill(const pugi::xml_node& n) {
  // GenCase combines words with '|' (add) and '^' (toggle, e.g. "all ^ top").
  const std::string s = text_of(n);
  bool face[6] = {}, solid = false;
  std::size_t i = 0;
  char op = '|';
  bool any = false;
  while (true) {
    const auto p = s.find_first_of("|^", i);
    const std::string w = casexml::trim(s.substr(i, p == std::string::npos ? std::string::npos : p - i));
    if (w.empty()) x_.fail(n, "", "empty word in boxfill '" + s + "'", kBoxfillAllowed);
    bool sel[6] = {};
    if (w == "all") std::fill(sel, sel + 6, true);
    else if (w == "solid") solid = (op == '|') ? true : !solid;
    else {
      const auto f = std::find_if(kFaces, kFaces + 6, [&](const char* k) { return w == k; });
      if (f == kFaces + 6) x_.fail(n, "", "unknown boxfill value '" + w + "'", kBoxfillAllowed);
      sel[f - kFaces] = true;
    }
    for (int k = 0; k < 6; ++k)
      if (sel[k]) face[k] = (op == '|') ? true : !face[k];
    any = true;
    if (p == std::string::npos) break;
    op = s[p];
    i = p + 1;
  }
  std::vector<std::string> out;
  if (solid) out.push_back("solid");
  for (int k = 0; k < 6; ++k)
    if (face[k]) out.push_back(kFaces[k]);
  if (!any || out.empty()) x_.fail(n, "", "boxfill '" + s + "' selects nothing", kBoxfillAllowed);
  return out;
}

void Reader::box_geometry(const pugi::xml_node& n, DrawCommand& d) {
  auto pt = x_.required_child(n, "point", "<point x= y= z=/> and <size .../> or <endpoint .../>");
  auto sz = x_.child(n, "size");
  auto ep = x_.child(n, "endpoint");
  if (!sz == !ep) x_.fail(n, "", "give exactly one of <size> and <endpoint>", "<size x= y= z=/> or <endpoint x= y= z=/>");
  Vec3d p = x_.vec(pt), s = sz ? x_.vec(sz) : x_.vec(ep) - p;
  // A negative extent means the same box drawn from the other corner.
  if (s.x < 0) p.x += s.x, s.x = -s.x;
  if (s.y < 0) p.y += s.y, s.y = -s.y;
  if (s.z < 0) p.z += s.z, s.z = -s.z;
  d.points = {p};
  d.size = s;
}

void Reader::command(const pugi::xml_node& n) {
  using Op = DrawCommand::Op;
  const std::string name = n.name();
  DrawCommand d{};
  d.line = x_.line(n);
  auto push = [&](Op op) { d.op = op; c_.commands.push_back(d); };
  if (name == "setshapemode" || name == "shapeout") return;  // visual output only
  if (name == "setmkfluid" || name == "setmkbound") {
    const bool fluid = name == "setmkfluid";
    const int count = fluid ? c_.mk_fluidcount : c_.mk_boundcount;
    d.mk = x_.integer(n, "mk");
    if (d.mk < 0 || d.mk >= count)
      x_.fail(n, "mk", "mk " + std::to_string(d.mk) + " is out of range",
              "0 .. " + std::to_string(count - 1) + " (mkconfig " + (fluid ? "fluidcount" : "boundcount") + "=" +
                  std::to_string(count) + ")");
    return push(fluid ? Op::setmkfluid : Op::setmkbound);
  }
  if (name == "setmkvoid") return push(Op::setmkvoid);
  if (name == "setdrawmode") {
    d.mode = x_.str(n, "mode", "full, solid, face");
    if (d.mode != "full" && d.mode != "solid" && d.mode != "face")
      x_.fail(n, "mode", "unknown draw mode '" + d.mode + "'", "full, solid, face");
    return push(Op::setdrawmode);
  }
  if (name == "drawbox") {
    check_children(n, {"boxfill", "point", "size", "endpoint"});
    auto bf = x_.child(n, "boxfill");
    d.boxfill = bf ? boxfill(bf) : std::vector<std::string>{"solid"};
    box_geometry(n, d);
    return push(Op::drawbox);
  }
  if (name == "drawcylinder" || name == "drawsphere") {
    const bool cyl = name == "drawcylinder";
    check_children(n, {"point"});
    d.radius = positive(n, "radius", "radius");
    for (auto p : n.children("point")) d.points.push_back(x_.vec(p));
    if (d.points.size() != (cyl ? 2u : 1u))
      x_.fail(n, "", name + " needs " + (cyl ? "two <point> (the axis ends)" : "one <point> (the centre)"),
              cyl ? "two <point x= y= z=/>" : "one <point x= y= z=/>");
    if (cyl && norm2(d.points[1] - d.points[0]) == 0)
      x_.fail(n, "", "the two points of the cylinder axis coincide", "two distinct points");
    return push(cyl ? Op::drawcylinder : Op::drawsphere);
  }
  if (name == "fillbox") {
    check_children(n, {"modefill", "point", "size", "endpoint"});
    d.seed = x_.vec(n);
    auto mf = x_.child(n, "modefill");
    d.mode = mf ? text_of(mf) : "void";
    if (d.mode != "void") x_.fail(mf, "", "modefill '" + d.mode + "' is not supported", "void");
    box_geometry(n, d);
    return push(Op::fillbox);
  }
  if (name == "move") { d.vec = x_.vec(n); return push(Op::move); }
  if (name == "scale") {
    d.size = x_.vec(n);
    if (d.size.x == 0 || d.size.y == 0 || d.size.z == 0)
      x_.fail(n, "", "scale factors must not be 0", "non-zero x, y, z");
    return push(Op::scale);
  }
  if (name == "rotate" || name == "rotateline") {
    d.angle = x_.num(n, "ang");
    Vec3d p0{0, 0, 0};
    if (name == "rotate") {
      d.vec = x_.vec(n);
    } else {  // rotation about the line through two points = move, rotate, move back
      std::vector<Vec3d> p;
      for (auto q : n.children("point")) p.push_back(x_.vec(q));
      if (p.size() != 2) x_.fail(n, "", "rotateline needs two <point>", "two <point x= y= z=/>");
      p0 = p[0];
      d.vec = p[1] - p[0];
    }
    if (norm2(d.vec) == 0) x_.fail(n, "", "the rotation axis is zero", "a non-zero axis x, y, z");
    if (name == "rotateline") {
      DrawCommand m = d;
      m.op = Op::move;
      m.vec = p0;
      c_.commands.push_back(m);
      push(Op::rotate);
      m.vec = -1.0 * p0;
      c_.commands.push_back(m);
      return;
    }
    return push(Op::rotate);
  }
  if (name == "matrixreset") return push(Op::matrixreset);
  x_.fail(n, "", "unsupported geometry command <" + name + ">", kCommandsAllowed);
}

void Reader::motion(const pugi::xml_node& mo) {
  std::set<int> refs;
  for (auto obj : x_.children(mo)) {
    const std::string oname = obj.name();
    if (oname != "objreal")
      x_.fail(obj, "", "<" + oname + "> in <motion> is not supported (virtual objects <obj> neither)", "objreal");
    MotionObject m;
    m.ref_mk = x_.integer(obj, "ref");
    if (m.ref_mk < 0 || m.ref_mk >= c_.mk_boundcount)
      x_.fail(obj, "ref", "ref " + std::to_string(m.ref_mk) + " is not a boundary mk",
              "0 .. " + std::to_string(c_.mk_boundcount - 1));
    if (!refs.insert(m.ref_mk).second) x_.fail(obj, "ref", "a second motion for the same mk", "one objreal per mk");
    pugi::xml_node begin;
    std::map<int, pugi::xml_node> ids;
    for (auto n : x_.children(obj)) {
      const std::string name = n.name();
      if (name == "begin") {
        if (begin) x_.fail(n, "", "<begin> given twice", "one <begin>");
        begin = n;
        continue;
      }
      MotionSegment s;
      if (name == "wait") s.kind = MotionSegment::Kind::wait;
      else if (name == "mvrect") s.kind = MotionSegment::Kind::mvrect;
      else if (name == "mvrectace") s.kind = MotionSegment::Kind::mvrectace;
      else x_.fail(n, "", "unsupported movement <" + name + ">", "begin, wait, mvrect, mvrectace");
      s.id = x_.integer(n, "id");
      s.duration = x_.num(n, "duration");
      s.next = x_.integer_or(n, "next", -1);
      if (!ids.emplace(s.id, n).second) x_.fail(n, "id", "movement id " + std::to_string(s.id) + " is used twice", "unique ids");
      if (s.kind == MotionSegment::Kind::mvrect) {
        s.vel = x_.vec(x_.required_child(n, "vel", "<vel x= y= z=/>"));
      } else if (s.kind == MotionSegment::Kind::mvrectace) {
        s.ace = x_.vec(x_.required_child(n, "ace", "<ace x= y= z=/>"));
        auto vi = x_.child(n, "velini");
        auto vp = x_.child(n, "velprev");
        if (vi && vp) x_.fail(vp, "", "give either <velini> or <velprev>", "one of velini, velprev");
        // Without velini GenCase continues from the previous movement's final velocity.
        s.velprev = !vi;
        if (vi) s.vel = x_.vec(vi);
      }
      m.segments.push_back(s);
    }
    if (m.segments.empty()) x_.fail(obj, "", "objreal has no movements", "wait, mvrect, mvrectace");
    for (const auto& s : m.segments)
      if (s.next != -1 && !ids.count(s.next))
        x_.fail(ids[s.id], "next", "next=" + std::to_string(s.next) + " names no movement", "an id of this objreal");
    if (begin) {
      m.begin_mov = x_.integer(begin, "mov");
      m.start = x_.num_or(begin, "start", 0);
      m.finish = x_.num_or(begin, "finish", -1);
      if (!ids.count(m.begin_mov))
        x_.fail(begin, "mov", "mov=" + std::to_string(m.begin_mov) + " names no movement", "an id of this objreal");
      if (m.start < 0) x_.fail(begin, "start", "start must be >= 0", "a number >= 0");
    } else {
      m.begin_mov = m.segments.front().id;
    }
    c_.motions.push_back(m);
  }
}

void Reader::initials(const pugi::xml_node& in) {
  for (auto n : x_.children(in)) {
    const std::string name = n.name();
    if (name != "velocity") x_.fail(n, "", "unsupported initial condition <" + name + ">", "velocity");
    if (!x_.children(n).empty())
      x_.fail(x_.children(n).front(), "", "velocity profiles and <onlypos> are not supported",
              "<velocity mkfluid= x= y= z=/>");
    InitialVelocity v;
    v.mkfluid = x_.integer(n, "mkfluid");
    if (v.mkfluid < 0 || v.mkfluid >= c_.mk_fluidcount)
      x_.fail(n, "mkfluid", "mkfluid " + std::to_string(v.mkfluid) + " is out of range",
              "0 .. " + std::to_string(c_.mk_fluidcount - 1));
    v.vel = x_.vec(n);
    c_.initials.push_back(v);
  }
}

}  // namespace

CaseDef read_case_string(const std::string& xml, const std::string& name_for_errors) {
  CaseDef c;
  c.file = name_for_errors;
  c.name = case_name(name_for_errors);
  XmlContext x(name_for_errors, xml);
  pugi::xml_document doc;
  const auto res = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!res)
    throw CaseError(name_for_errors, x.line_at_offset(res.offset), "xml", "",
                    std::string("malformed XML: ") + res.description());
  auto root = doc.document_element();
  if (!root) throw CaseError(name_for_errors, 1, "xml", "", "the document has no root element", "case");
  Reader(x, c).read(root);
  return c;
}

CaseDef read_case(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CaseError(path, 0, "case", "", "cannot open the case file");
  std::ostringstream ss;
  ss << f.rdbuf();
  CaseDef c = read_case_string(ss.str(), path);
  return c;
}

}  // namespace fsph
