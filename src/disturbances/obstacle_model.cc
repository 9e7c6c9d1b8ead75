// SPDX-License-Identifier: MIT
#include "disturbances/obstacle_model.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "scenario/scenario.h"

namespace armbench {
namespace {

std::string Join(const std::vector<double>& v) {
  std::string s;
  char b[40];
  for (double x : v) {
    std::snprintf(b, sizeof(b), "%.17g", x);
    s += (s.empty() ? "" : " ") + std::string(b);
  }
  return s;
}

std::string GeomXml(const ObstacleConfig& o) {
  return "<geom name=\"" + o.name + "\" type=\"" + o.geom + "\" pos=\"" + Join(o.pos) +
         "\" size=\"" + Join(o.size) + "\" solref=\"" + Join(o.solref) + "\" solimp=\"" +
         Join(o.solimp) + "\" contype=\"0\" conaffinity=\"2\" rgba=\"0.8 0.15 0.15 0.6\"/>\n";
}

}  // namespace

MjModelPtr LoadPlantModel(const Scenario& s) {
  std::string geoms;
  std::string first_path;
  for (const auto& d : s.disturbances)
    if (d.kind == DisturbanceKind::kObstacle) {
      geoms += GeomXml(d.obstacle);
      if (first_path.empty()) first_path = d.path;
    }
  if (geoms.empty()) return LoadMjcf(s.model, s.file + ": model");
  std::ifstream in(s.model, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  if (xml.find("file=") != std::string::npos)
    throw InputError(s.file, first_path,
                     "an obstacle needs a plant MJCF without file references (meshes, includes): "
                     "the model with the obstacle is loaded from memory");
  const size_t at = xml.rfind("</worldbody>");
  if (at == std::string::npos)
    throw InputError(s.file, first_path,
                     "the plant MJCF has no </worldbody> to add the obstacle to");
  xml.insert(at, geoms);
  MjModelPtr m = LoadMjcfString(xml);
  mjModel* mm = m.get();
  for (int g = 0; g < mm->ngeom; ++g)
    if (mm->geom_bodyid[g] != 0) mm->geom_contype[g] |= 2;
  mm->opt.disableflags &= ~mjDSBL_CONTACT;
  return m;
}

void CheckObstaclesClear(const Scenario& s, const mjModel* m, const Eigen::VectorXd& q) {
  bool any = false;
  for (const auto& d : s.disturbances) any |= d.kind == DisturbanceKind::kObstacle;
  if (!any) return;
  MjDataPtr data(mj_makeData(m));
  mjData* d = data.get();
  for (int j = 0; j < q.size(); ++j) d->qpos[j] = q[j];
  mj_kinematics(m, d);
  mj_collision(m, d);
  for (const auto& c : s.disturbances) {
    if (c.kind != DisturbanceKind::kObstacle) continue;
    const int g = mj_name2id(m, mjOBJ_GEOM, c.obstacle.name.c_str());
    for (int k = 0; k < d->ncon; ++k)
      if ((d->contact[k].geom1 == g || d->contact[k].geom2 == g) && d->contact[k].dist < 0) {
        const int other = d->contact[k].geom1 == g ? d->contact[k].geom2 : d->contact[k].geom1;
        const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[other]);
        char buf[200];
        std::snprintf(buf, sizeof(buf),
                      "obstacle '%s' overlaps the arm at t = 0 (body '%s', penetration %.3g m); "
                      "move it out of the arm's initial pose",
                      c.obstacle.name.c_str(), body ? body : "?", -d->contact[k].dist);
        throw InputError(s.file, c.path + ".pos", buf);
      }
  }
}

}  // namespace armbench
