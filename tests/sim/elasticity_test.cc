// Ground elasticity (elasticity.h): a box dropped on flat ground sinks deeper and rebounds higher
// as the elasticity grows from 1 (hard) to 5 and 10 (the paper's moderately and highly elastic
// ground).
#include "sarnwalk/sim/elasticity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sarnwalk/sim/course.h"
#include "sarnwalk/sim/model_loader.h"
#include "sim/terrain_probe.h"

namespace sarnwalk::sim {
namespace {

struct DropResult {
  double max_penetration = 0;   // m, deepest contact over the drop
  double rest_penetration = 0;  // m, contact depth at the end (box at rest or nearly)
  double rebound = 0;           // m, highest box bottom above the floor after the first impact
};

// drops a 0.2 x 0.2 x 0.1 m, 5 kg box from 0.10 m onto the flat course at elasticity e with an
// elastic layer `layer` m thick (0 = no rigid base), with the trial time step (0.0372 s / 8), for 6
// s.
DropResult DropBox(double e, double layer = 0.0) {
  CourseWorld w =
      MakeCourse("flat", {"elasticity=" + std::to_string(e), "layer=" + std::to_string(layer)})
          ->Build(1);
  w.worldbody_xml +=
      "    <body name=\"box\" pos=\"0 0 0.15\"><freejoint/>"
      "<geom type=\"box\" size=\"0.1 0.1 0.05\" mass=\"5\" contype=\"1\" "
      "conaffinity=\"1\"/></body>\n";
  std::string xml = TerrainOnlyXml(w);
  xml.insert(xml.find("<asset>"), "<option timestep=\"0.00465\"/>\n  ");
  UniqueMjModel m(LoadModelXml(xml));
  UniqueMjData d(mj_makeData(m.get()));
  DropResult r;
  bool impacted = false, rising = false;
  double prev_z = 1e9;
  const int steps = static_cast<int>(6.0 / m->opt.timestep);
  for (int i = 0; i < steps; ++i) {
    mj_step(m.get(), d.get());
    const double bottom = d->qpos[2] - 0.05;
    double pen = 0;
    for (int c = 0; c < d->ncon; ++c) pen = std::max(pen, -d->contact[c].dist);
    r.max_penetration = std::max(r.max_penetration, pen);
    if (d->ncon > 0) impacted = true;
    if (impacted && bottom > prev_z) rising = true;
    if (rising) r.rebound = std::max(r.rebound, bottom);
    prev_z = bottom;
    if (i >= steps - 100) r.rest_penetration += pen / 100;  // mean over the last 100 steps
    EXPECT_EQ(d->warning[mjWARN_BADQACC].number, 0);
  }
  return r;
}

TEST(Elasticity, MappingIsMonotoneAndDocumented) {
  const GroundContact hard = ElasticGround(1), soft = ElasticGround(10);
  EXPECT_DOUBLE_EQ(hard.time_const, kHardTimeConst);
  EXPECT_NEAR(hard.stiffness, 10000, 1e-9);
  EXPECT_NEAR(soft.stiffness, 1000, 1e-9);  // 10x softer
  EXPECT_DOUBLE_EQ(hard.damp_ratio, 1.0);
  EXPECT_NEAR(soft.damp_ratio, 1 / std::sqrt(10.0), 1e-12);  // less damped
  EXPECT_NEAR(soft.time_const, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(hard.solref[0], hard.time_const);
  EXPECT_DOUBLE_EQ(hard.solref[1], hard.damp_ratio);
}

// the elastic layer alone (no rigid base)
TEST(Elasticity, SinkAndReboundGrowWithElasticity) {
  const DropResult e1 = DropBox(1), e5 = DropBox(5), e10 = DropBox(10);
  std::printf("elasticity  max_pen_mm  rest_pen_mm  rebound_mm\n");
  for (auto [e, r] : {std::pair{1, e1}, {5, e5}, {10, e10}}) {
    std::printf("%10d  %10.2f  %11.3f  %10.2f\n", e, 1e3 * r.max_penetration,
                1e3 * r.rest_penetration, 1e3 * r.rebound);
  }
  EXPECT_LT(e1.max_penetration, e5.max_penetration);
  EXPECT_LT(e5.max_penetration, e10.max_penetration);
  EXPECT_LT(e1.rest_penetration, e5.rest_penetration);
  EXPECT_LT(e5.rest_penetration, e10.rest_penetration);
  EXPECT_LT(e1.rebound, 0.002);               // hard ground: no bounce (< 2 mm)
  EXPECT_GT(e5.rebound, e1.rebound + 0.002);  // moderately elastic: > 2 mm of a 100 mm drop
  EXPECT_GT(e10.rebound, 2 * e5.rebound);
  EXPECT_GT(e10.rebound, 0.008);  // highly elastic: > 8 mm of a 100 mm drop
  EXPECT_GT(e10.max_penetration, 3 * e1.max_penetration);
}

// the rigid base under the elastic layer (elasticity.h): the e = 10 box, which sinks 29 mm into the
// layer alone, stops at the 20 mm layer (a few mm into the hard base); the e = 5 box (18 mm) does
// not reach a 30 mm layer and drops as without a base.
TEST(Elasticity, TheRigidBaseStopsTheSinkAtTheLayer) {
  const DropResult free10 = DropBox(10), based10 = DropBox(10, 0.02);
  EXPECT_GT(free10.max_penetration, 0.025);
  EXPECT_GT(based10.max_penetration, 0.018);
  EXPECT_LT(based10.max_penetration, 0.02 + 0.004);
  EXPECT_LT(based10.rebound, free10.rebound);
  const DropResult free5 = DropBox(5), based5 = DropBox(5, 0.03);
  EXPECT_DOUBLE_EQ(based5.max_penetration, free5.max_penetration);
  EXPECT_DOUBLE_EQ(based5.rebound, free5.rebound);
}

// the base is a hard, invisible copy of every terrain geom, `layer` lower, only on elastic ground.
TEST(Elasticity, EveryTerrainGeomGetsABaseOnlyOnElasticGround) {
  const auto count = [](const std::string& xml, const std::string& what) {
    size_t n = 0;
    for (size_t at = xml.find(what); at != std::string::npos; at = xml.find(what, at + 1)) ++n;
    return n;
  };
  for (const char* course : {"flat", "gap", "rough", "obstacle", "stairs"}) {
    const std::string hard = MakeCourse(course, {})->Build(1).worldbody_xml;
    const std::string soft = MakeCourse(course, {"elasticity=10"})->Build(1).worldbody_xml;
    const std::string none =
        MakeCourse(course, {"elasticity=10", "layer=0"})->Build(1).worldbody_xml;
    EXPECT_EQ(count(hard, "_base\""), 0u) << course;
    EXPECT_EQ(count(none, "_base\""), 0u) << course;
    EXPECT_EQ(count(soft, "_base\""), count(soft, "<geom ") / 2) << course;
    EXPECT_EQ(count(soft, "rgba=\"0 0 0 0\""), count(soft, "_base\"")) << course;
  }
  const std::string floor =
      MakeCourse("flat", {"elasticity=5", "layer=0.03"})->Build(1).worldbody_xml;
  EXPECT_NE(
      floor.find("name=\"course_floor_base\" type=\"plane\" size=\"0 0 0.05\" pos=\"0 0 -0.03\""),
      std::string::npos)
      << floor;
}

}  // namespace
}  // namespace sarnwalk::sim
