#include "mujoco_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "engine/actuation.hpp"
#include "ubot/export.hpp"

namespace peers {

namespace {

// MuJoCo prints its warnings (and writes MUJOCO_LOG.TXT); the bench reads
// them from mjData's warning counters instead, so its output stays its own.
void quietWarning(const char*) {}

std::string num(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

}  // namespace

MujocoSettings mujocoDefaults() {
  MujocoSettings s;
  s.contact_timeconst = s.limit_timeconst = 0.02;
  return s;
}

std::string describe(const MujocoSettings& s) {
  const MujocoSettings d;
  std::string changed;  // a spread variant's settings, where they differ from the bench's
  if (s.impratio != d.impratio) changed += ", impratio " + num(s.impratio);
  if (s.noslip_iterations != d.noslip_iterations) changed += ", " + std::to_string(s.noslip_iterations) + " noslip iterations";
  char buf[480];
  std::snprintf(buf, sizeof buf,
                "solref %g %g on contacts, %g %g on joint limits (MuJoCo's default 0.02 1); %s cones, %s%s; solimp, "
                "Newton solver at their defaults; servos: our law into qfrc_applied, actuators off",
                s.contact_timeconst, s.contact_dampratio, s.limit_timeconst, s.limit_dampratio,
                s.elliptic_cones ? "elliptic" : "pyramidal", s.rk4 ? "RK4" : "Euler", changed.c_str());
  return buf;
}

std::string mujocoVersion() { return mj_versionString(); }

mjModel* loadMjcf(const std::string& xml) {
  static const bool quiet = (mju_user_warning = quietWarning, true);
  (void)quiet;
  // mjVFS holds 2000 file names of 1000 characters: too big for the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "robot.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make a virtual file for the MJCF");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("MuJoCo cannot load the MJCF: ") + error);
  return m;
}

void applySettings(mjModel* m, const MujocoSettings& s) {
  for (int g = 0; g < m->ngeom; ++g) {
    m->geom_solref[mjNREF * g] = s.contact_timeconst;
    m->geom_solref[mjNREF * g + 1] = s.contact_dampratio;
  }
  // Explicit pairs (the export's partly excluded body pairs) carry their own.
  for (int p = 0; p < m->npair; ++p) {
    m->pair_solref[mjNREF * p] = s.contact_timeconst;
    m->pair_solref[mjNREF * p + 1] = s.contact_dampratio;
  }
  for (int j = 0; j < m->njnt; ++j) {
    m->jnt_solref[mjNREF * j] = s.limit_timeconst;
    m->jnt_solref[mjNREF * j + 1] = s.limit_dampratio;
  }
  m->opt.cone = s.elliptic_cones ? mjCONE_ELLIPTIC : mjCONE_PYRAMIDAL;
  m->opt.impratio = s.impratio;
  m->opt.noslip_iterations = s.noslip_iterations;
  m->opt.integrator = s.rk4 ? mjINT_RK4 : mjINT_EULER;
  // The export's affine actuators have no torque-speed envelope; our servo law
  // is applied through qfrc_applied instead.
  m->opt.disableflags |= mjDSBL_ACTUATION;
}

MujocoModel::MujocoModel(const ubot::Robot& r, const MujocoSettings& s) : model_(r.model) {
  m_ = loadMjcf(ubot::exportMjcf(r));
  applySettings(m_, s);
  for (int j = 0; j < model_.numJoints(); ++j) {
    const int id = mj_name2id(m_, mjOBJ_JOINT, model_.joint_names[j].c_str());
    if (id < 0) {
      mj_deleteModel(m_);
      throw std::runtime_error("MuJoCo model has no joint " + model_.joint_names[j]);
    }
    qpos_.push_back(m_->jnt_qposadr[id]);
    dof_.push_back(m_->jnt_dofadr[id]);
  }
  ground_ = mj_name2id(m_, mjOBJ_GEOM, "ground");
}

MujocoModel::~MujocoModel() { mj_deleteModel(m_); }

MujocoRobot::MujocoRobot(const MujocoModel& m) : m_(m), d_(mj_makeData(m.get())), scratch_(mj_makeData(m.get())) {}

MujocoRobot::~MujocoRobot() {
  mj_deleteData(scratch_);
  mj_deleteData(d_);
}

void MujocoRobot::step(const double* targets) {
  const engine::Model& em = m_.model();
  for (int j = 0; j < em.numJoints(); ++j) {
    if (!em.servo[j].enabled) continue;
    d_->qfrc_applied[m_.dofOf(j)] =
        engine::jointServoTorque(em, j, targets[j], d_->qpos[m_.qposOf(j)], d_->qvel[m_.dofOf(j)]);
  }
  mj_step(m_.get(), d_);
}

engine::Vec3 MujocoRobot::centerOfMass() {
  std::copy_n(d_->qpos, m_.get()->nq, scratch_->qpos);
  mj_kinematics(m_.get(), scratch_);
  mj_comPos(m_.get(), scratch_);
  return {scratch_->subtree_com[0], scratch_->subtree_com[1], scratch_->subtree_com[2]};  // body 0: everything
}

bool MujocoRobot::healthy() const {
  // MuJoCo resets the data itself after a bad acceleration; the counters tell.
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC})
    if (d_->warning[w].number > 0) return false;
  const double limit = m_.model().options.max_speed;
  for (int i = 0; i < m_.get()->nv; ++i)
    if (!(std::abs(d_->qvel[i]) < limit)) return false;
  return true;
}

double mujocoRestingBoxDepth(const engine::Options& world, double mass, const engine::Vec3& size,
                             const MujocoSettings& s, double seconds) {
  const engine::Vec3& g = world.gravity;
  std::ostringstream xml;
  xml << "<mujoco><option timestep=\"" << num(world.dt) << "\" gravity=\"" << num(g.x()) << ' ' << num(g.y()) << ' '
      << num(g.z()) << "\"/><worldbody><geom name=\"ground\" type=\"plane\" size=\"0 0 1\"/>"
      << "<body pos=\"0 0 " << num(0.5 * size.z()) << "\"><freejoint/><geom type=\"box\" size=\""
      << num(0.5 * size.x()) << ' ' << num(0.5 * size.y()) << ' ' << num(0.5 * size.z()) << "\" mass=\"" << num(mass)
      << "\"/></body></worldbody></mujoco>";
  mjModel* m = loadMjcf(xml.str());
  applySettings(m, s);
  mjData* d = mj_makeData(m);
  const long steps = std::lround(seconds / world.dt);
  for (long k = 0; k < steps; ++k) mj_step(m, d);
  mj_forward(m, d);  // the contacts of the final state
  double depth = 0;
  for (int c = 0; c < d->ncon; ++c) depth = std::max(depth, -d->contact[c].dist);
  mj_deleteData(d);
  mj_deleteModel(m);
  return depth;
}

}  // namespace peers
