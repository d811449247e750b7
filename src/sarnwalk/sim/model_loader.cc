#include "sarnwalk/sim/model_loader.h"

#include <algorithm>
#include <mutex>

#include <mujoco/mujoco.h>

#include "sarnwalk/common/error.h"
#include "sarnwalk/sim/mujoco_messages.h"
#include "sarnwalk/sim/mujoco_version.h"

namespace sarnwalk::sim {
namespace {

void ReplaceMarker(std::string& xml, std::string_view marker, const std::string& content) {
  const auto at = xml.find(marker);
  if (at == std::string::npos) {
    throw UserError("robot model: expected the marker comment " + std::string(marker) +
                    " (see models/amos2.xml), not found");
  }
  xml.replace(at, marker.size(), content);
}

std::mutex compile_mutex;

// MuJoCo's in-memory file system holding one file (a copy of `text`), deleted on every way out.
class SingleFileVfs {
 public:
  SingleFileVfs(const char* name, const std::string& text) {
    mj_defaultVFS(&vfs_);
    if (mj_addBufferVFS(&vfs_, name, text.data(), static_cast<int>(text.size())) != 0) {
      mj_deleteVFS(&vfs_);
      throw UserError("MuJoCo: cannot create the in-memory model file");
    }
  }
  ~SingleFileVfs() { mj_deleteVFS(&vfs_); }
  SingleFileVfs(const SingleFileVfs&) = delete;
  SingleFileVfs& operator=(const SingleFileVfs&) = delete;
  const mjVFS* get() const { return &vfs_; }

 private:
  mjVFS vfs_;
};

}  // namespace

std::string ComposeModelXml(const std::string& robot_xml, const CourseWorld& world) {
  std::string xml = robot_xml;
  ReplaceMarker(xml, kCourseAssetMarker, world.asset_xml);
  ReplaceMarker(xml, kCourseWorldbodyMarker, world.worldbody_xml);
  return xml;
}

mjModel* LoadModelXml(const std::string& xml, std::string* warning) {
  RequireMatchingMujoco();
  InstallMujocoHandlers();
  constexpr char kName[] = "sarnwalk_model.xml";
  const SingleFileVfs vfs(kName, xml);
  char error[1024] = "";
  mjModel* model = nullptr;
  {
    std::lock_guard<std::mutex> lock(compile_mutex);
    try {
      model = mj_loadXML(kName, vfs.get(), error, sizeof error);
    } catch (const MujocoError& e) {
      throw UserError(std::string("MuJoCo error while compiling the model: ") + e.what());
    }
  }
  if (model == nullptr) throw UserError(std::string("MuJoCo could not compile the model: ") + error);
  if (error[0] != '\0') {  // a compiler warning
    if (warning != nullptr) {
      *warning = error;
    } else {
      mj_deleteModel(model);
      throw UserError(std::string("MuJoCo compiler warning: ") + error);
    }
  }
  return model;
}

void WriteHeightfields(mjModel* model, const CourseWorld& world) {
  for (const auto& h : world.heightfields) {
    const int id = mj_name2id(model, mjOBJ_HFIELD, h.name.c_str());
    if (id < 0) throw UserError("course: heightfield '" + h.name + "' is not in the model");
    if (model->hfield_nrow[id] != h.nrow || model->hfield_ncol[id] != h.ncol ||
        h.data.size() != static_cast<size_t>(h.nrow) * static_cast<size_t>(h.ncol)) {
      throw UserError("course: heightfield '" + h.name + "' has " + std::to_string(h.data.size()) +
                      " values for " + std::to_string(model->hfield_nrow[id]) + " x " +
                      std::to_string(model->hfield_ncol[id]) + " vertices");
    }
    std::copy(h.data.begin(), h.data.end(), model->hfield_data + model->hfield_adr[id]);
  }
}

}  // namespace sarnwalk::sim
