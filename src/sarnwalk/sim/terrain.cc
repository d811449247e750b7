#include "sarnwalk/sim/terrain.h"

#include <cassert>
#include <cstdio>

namespace sarnwalk::sim {

std::string TerrainAssets() {
  return R"(    <texture name="course_grid" type="2d" builtin="checker" rgb1="0.32 0.36 0.40" rgb2="0.22 0.25 0.28" width="256" height="256" mark="edge" markrgb="0.5 0.5 0.5"/>
    <material name="course_floor" texture="course_grid" texrepeat="8 8" texuniform="true" reflectance="0.05"/>
    <texture name="course_block_tex" type="2d" builtin="flat" rgb1="0.62 0.52 0.38" width="64" height="64" mark="edge" markrgb="0.35 0.28 0.2"/>
    <material name="course_block" texture="course_block_tex" texrepeat="4 4" texuniform="true"/>
)";
}

std::string FloorPlane(const GroundParams& ground) {
  std::string xml =
      "    <geom name=\"course_floor\" type=\"plane\" size=\"0 0 0.05\" "
      "material=\"course_floor\"" +
      GroundGeomAttributes(ground.elasticity, ground.friction) + "/>\n";
  if (HasRigidBase(ground.elasticity, ground.layer)) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "    <geom name=\"course_floor_base\" type=\"plane\" size=\"0 0 0.05\""
                  " pos=\"0 0 %.9g\"",
                  -ground.layer);
    xml += buf + RigidBaseAttributes(ground.friction) + "/>\n";
  }
  return xml;
}

std::string TerrainBox(const std::string& name, double x0, double x1, double y0, double y1,
                       double bottom, double top, const GroundParams& ground,
                       const char* material) {
  assert(x1 > x0 && y1 > y0 && top > bottom);
  const auto box = [&](const std::string& geom, double dz, const char* attributes) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "    <geom name=\"%s\" type=\"box\" pos=\"%.9g %.9g %.9g\""
                  " size=\"%.9g %.9g %.9g\"%s",
                  geom.c_str(), 0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (bottom + top) + dz,
                  0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * (top - bottom), attributes);
    return std::string(buf);
  };
  const std::string look = " material=\"" + std::string(material) + "\"";
  std::string xml = box(name, 0.0, look.c_str()) +
                    GroundGeomAttributes(ground.elasticity, ground.friction) + "/>\n";
  if (HasRigidBase(ground.elasticity, ground.layer)) {
    xml += box(name + "_base", -ground.layer, "") + RigidBaseAttributes(ground.friction) + "/>\n";
  }
  return xml;
}

std::string TerrainHeightfieldAsset(const std::string& name, int nrow, int ncol, double half_x,
                                    double half_y, double height) {
  assert(nrow >= 2 && ncol >= 2 && height > 0);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "    <hfield name=\"%s\" nrow=\"%d\" ncol=\"%d\" size=\"%.9g %.9g %.9g 0.05\"/>\n",
                name.c_str(), nrow, ncol, half_x, half_y, height);
  return buf;
}

std::string TerrainHeightfield(const std::string& name, const std::string& hfield, double x,
                               double y, double z, const GroundParams& ground,
                               const char* material) {
  const auto geom = [&](const std::string& geom_name, double dz) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "    <geom name=\"%s\" type=\"hfield\" hfield=\"%s\" pos=\"%.9g %.9g %.9g\"",
                  geom_name.c_str(), hfield.c_str(), x, y, z + dz);
    return std::string(buf);
  };
  std::string xml = geom(name, 0.0) + " material=\"" + material + "\"" +
                    GroundGeomAttributes(ground.elasticity, ground.friction) + "/>\n";
  if (HasRigidBase(ground.elasticity, ground.layer)) {
    xml += geom(name + "_base", -ground.layer) + RigidBaseAttributes(ground.friction) + "/>\n";
  }
  return xml;
}

}  // namespace sarnwalk::sim
