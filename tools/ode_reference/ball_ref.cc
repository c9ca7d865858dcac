// ball_ref.cc - ODE reference for the ball physics of the RoboCup 3D soccer
// server (SimSpark 0.3.2 / rcssserver3d).
//
// Purpose: a calibration reference.  It rebuilds, with plain ODE, the physics
// settings the soccer server uses for the ball (world parameters, integrator,
// contact surfaces, drag) and runs a few experiments whose results can be
// compared with another simulator:
//
//   1. drop   - ball released at rest from centre z = 1 m (rebound apexes,
//               penetration at first impact, resting height);
//   2. roll   - ball resting on the ground given a horizontal velocity v0
//               (travel distance, distance-time profile);
//   3. strike - a box "foot" moving at constant speed hits the resting ball
//               (ball speed / foot speed), in three variants:
//                 A: heavy (1000 kg) foot, velocity forced to vf every step;
//                 B: like A, but stopped one step after the first contact step;
//                 C: light (0.2 kg) foot, driven at vf until the first
//                    contact step, free afterwards;
//   4. impact log - step-by-step state around the impact of the centre hit at
//               vf = 3 m/s (variant A), with the contact penetration depths.
//
// Output: one JSON object on stdout, a human-readable summary on stderr.
//
// Conventions
//   * One simulation cycle = drag forces added to the ball, contact joints
//     rebuilt (group emptied, then dSpaceCollide), one dWorldStep of 0.02 s.
//     This is the order of SimSpark's scene update (pre-physics controllers,
//     collide, step).
//   * "State after step k" is the state at time t = k * 0.02 s counted from the
//     start of the experiment; the contacts listed for step k are the ones
//     detected on the configuration before step k and used by step k.
//
// Build: see build.sh (g++ -O2, pkg-config ode).  Needs ODE in double
// precision (Debian's libode-dev is).

#include <ode/ode.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

namespace {

// ---------------------------------------------------------------------------
// Server settings (rcssserver3d / SimSpark 0.3.2)
// ---------------------------------------------------------------------------
const double kStep = 0.02;  // one dWorldStep per 20 ms cycle
const double kGravity = -9.81;
const double kWorldCFM = 1e-5;
const double kWorldERP = 0.2;
const double kSurfaceLayer = 0.001;
const int kMaxContacts = 4;  // per geom pair

const double kBallRadius = 0.042;
const double kBallMass = 0.026;
const double kBallLinearDrag = 0.01;      // force  = -0.01    * v
const double kBallAngularDrag = 0.00005;  // torque = -0.00005 * omega

// Striker ("foot") box: 0.08 along x (direction of motion), 0.16 along y,
// 0.03 along z.  Its front (+x) face hits the ball.
const double kFootX = 0.08, kFootY = 0.16, kFootZ = 0.03;
const double kFootHeavyMass = 1000.0;
const double kFootLightMass = 0.2;
const double kFootGap = 0.10;  // front face to ball surface at start

// Contact surface shared by both ball pairs; only soft ERP / CFM differ.
dSurfaceParameters MakeSurface(double softErp, double softCfm) {
  dSurfaceParameters s = {};
  s.mode = dContactBounce | dContactSoftERP | dContactSoftCFM | dContactSlip1 | dContactSlip2;
  s.mu = dInfinity;
  s.bounce = 0.8;
  s.bounce_vel = 0.8;
  s.soft_erp = softErp;
  s.soft_cfm = softCfm;
  s.slip1 = 0.3025;
  s.slip2 = 0.3025;
  return s;
}
const dSurfaceParameters kBallGround = MakeSurface(0.35, 0.05);
const dSurfaceParameters kFootBall = MakeSurface(0.55, 0.02505);

// ---------------------------------------------------------------------------
// Small helpers
// ---------------------------------------------------------------------------
std::string Fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

// Number formatting for the JSON output (finite values only, else null).
std::string Num(double v) {
  if (!std::isfinite(v)) return "null";
  return Fmt("%.6g", v);
}

std::string NumArray(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + Num(v[i]);
  return s + "]";
}

double Norm3(const dReal* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// ---------------------------------------------------------------------------
// The simulated scene: world, ground plane, ball, optional striker
// ---------------------------------------------------------------------------
enum PairKind { kPairNone, kPairBallGround, kPairFootBall };

struct ContactRec {
  PairKind kind;
  double depth;   // penetration depth reported by dCollide
  double nx, nz;  // contact normal, x and z components, pointing into the ball's push direction
};

struct Scene {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contactGroup = nullptr;
  dGeomID ground = nullptr;
  dBodyID ball = nullptr;
  dGeomID ballGeom = nullptr;
  dBodyID foot = nullptr;
  dGeomID footGeom = nullptr;
  std::vector<ContactRec> contacts;  // contacts used by the current step

  Scene() {
    world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, kGravity);
    dWorldSetCFM(world, kWorldCFM);
    dWorldSetERP(world, kWorldERP);
    dWorldSetContactSurfaceLayer(world, kSurfaceLayer);
    // Contact max correcting velocity is left at the ODE default (dInfinity).
    // Auto-disable with ODE's default thresholds (0.01 linear / angular,
    // 10 idle steps); set before creating bodies, which copy these defaults.
    dWorldSetAutoDisableFlag(world, 1);
    space = dSimpleSpaceCreate(nullptr);
    contactGroup = dJointGroupCreate(0);
    ground = dCreatePlane(space, 0, 0, 1, 0);  // z = 0

    ball = dBodyCreate(world);
    dMass m;
    dMassSetSphereTotal(&m, kBallMass, kBallRadius);
    dBodySetMass(ball, &m);
    ballGeom = dCreateSphere(space, kBallRadius);
    dGeomSetBody(ballGeom, ball);
  }

  ~Scene() {
    dJointGroupDestroy(contactGroup);
    dSpaceDestroy(space);  // destroys the geoms too
    dWorldDestroy(world);
  }

  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Place the ball at rest at (x, y, z) and wake it up.
  void PlaceBall(double x, double y, double z) {
    dBodySetPosition(ball, x, y, z);
    dBodySetLinearVel(ball, 0, 0, 0);
    dBodySetAngularVel(ball, 0, 0, 0);
    dMatrix3 r;
    dRSetIdentity(r);
    dBodySetRotation(ball, r);
    dBodyEnable(ball);
  }

  // Add the striker box (no gravity) with its centre at (x, 0, z).
  void AddFoot(double mass, double x, double z) {
    foot = dBodyCreate(world);
    dMass m;
    dMassSetBoxTotal(&m, mass, kFootX, kFootY, kFootZ);
    dBodySetMass(foot, &m);
    dBodySetGravityMode(foot, 0);
    dBodySetPosition(foot, x, 0, z);
    footGeom = dCreateBox(space, kFootX, kFootY, kFootZ);
    dGeomSetBody(footGeom, foot);
    dBodyEnable(foot);
  }

  PairKind Classify(dGeomID a, dGeomID b) const {
    auto is = [&](dGeomID g1, dGeomID g2) { return (a == g1 && b == g2) || (a == g2 && b == g1); };
    if (is(ballGeom, ground)) return kPairBallGround;
    if (footGeom && is(footGeom, ballGeom)) return kPairFootBall;
    return kPairNone;  // striker <-> ground: not needed, skipped
  }

  static void NearCallback(void* data, dGeomID o1, dGeomID o2) {
    Scene* s = static_cast<Scene*>(data);
    const PairKind kind = s->Classify(o1, o2);
    if (kind == kPairNone) return;
    dContact c[kMaxContacts];
    const int n = dCollide(o1, o2, kMaxContacts, &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      c[i].surface = (kind == kPairBallGround) ? kBallGround : kFootBall;
      dJointID j = dJointCreateContact(s->world, s->contactGroup, &c[i]);
      dJointAttach(j, dGeomGetBody(o1), dGeomGetBody(o2));
      // ODE's normal separates the pair when o1 is moved along it; store it
      // as the direction in which the contact pushes the ball.
      const double sign = (o1 == s->ballGeom) ? 1.0 : -1.0;
      s->contacts.push_back(
          {kind, c[i].geom.depth, sign * c[i].geom.normal[0], sign * c[i].geom.normal[2]});
    }
  }

  // One server cycle: ball drag, contact joints rebuilt, one dWorldStep.
  // Any striker control must be applied by the caller before Cycle().
  void Cycle() {
    const dReal* v = dBodyGetLinearVel(ball);
    const dReal* w = dBodyGetAngularVel(ball);
    dBodyAddForce(ball, -kBallLinearDrag * v[0], -kBallLinearDrag * v[1], -kBallLinearDrag * v[2]);
    dBodyAddTorque(ball, -kBallAngularDrag * w[0], -kBallAngularDrag * w[1],
                   -kBallAngularDrag * w[2]);
    dJointGroupEmpty(contactGroup);
    contacts.clear();
    dSpaceCollide(space, this, &Scene::NearCallback);
    dWorldStep(world, kStep);
  }

  int CountContacts(PairKind kind) const {
    int n = 0;
    for (const auto& c : contacts) n += (c.kind == kind);
    return n;
  }

  // Let a ball placed at (x, y, z) settle on the ground for the given time.
  void SettleBall(double x, double y, double z, double seconds) {
    PlaceBall(x, y, z);
    const int n = (int)std::lround(seconds / kStep);
    for (int i = 0; i < n; ++i) Cycle();
  }
};

// ---------------------------------------------------------------------------
// Experiment 1: drop
// ---------------------------------------------------------------------------
struct Apex {
  int step;
  double t, z;        // sampled maximum (state after a step)
  double tFit, zFit;  // parabola through the three samples around it
};

struct DropResult {
  std::vector<double> z;  // centre z at t = 0, 0.02, ..., 3.0 s
  std::vector<double> vz;
  std::vector<int> groundContacts;  // number of ball-ground contacts used by step k
  std::vector<Apex> apexes;
  double minZFirstImpact = NAN, tMinZ = NAN;
  int firstContactStep = -1;
  double vzBeforeImpact = NAN, vzAfterImpact = NAN;  // first impact
  double restZ = NAN;
  bool disabledAtEnd = false;
};

DropResult RunDrop() {
  DropResult r;
  Scene s;
  s.PlaceBall(0, 0, 1.0);
  const int nSteps = 150;  // 3 s
  r.z.push_back(1.0);
  r.vz.push_back(0.0);
  r.groundContacts.push_back(0);
  for (int k = 1; k <= nSteps; ++k) {
    s.Cycle();
    r.z.push_back(dBodyGetPosition(s.ball)[2]);
    r.vz.push_back(dBodyGetLinearVel(s.ball)[2]);
    r.groundContacts.push_back(s.CountContacts(kPairBallGround));
  }
  for (int k = 1; k <= nSteps; ++k)
    if (r.groundContacts[k] > 0) {
      r.firstContactStep = k;
      break;
    }

  // Apexes: local maxima of the sampled centre height after the first contact.
  for (int k = std::max(r.firstContactStep, 1); k < nSteps && r.apexes.size() < 3; ++k) {
    if (r.z[k] > r.z[k - 1] && r.z[k] >= r.z[k + 1]) {
      Apex a;
      a.step = k;
      a.t = k * kStep;
      a.z = r.z[k];
      // Parabolic interpolation through (k-1, k, k+1).
      const double y0 = r.z[k - 1], y1 = r.z[k], y2 = r.z[k + 1];
      const double den = y0 - 2 * y1 + y2;
      const double off = (den != 0) ? 0.5 * (y0 - y2) / den : 0.0;
      a.tFit = (k + off) * kStep;
      a.zFit = y1 - 0.25 * (y0 - y2) * off;
      r.apexes.push_back(a);
    }
  }
  // Minimum centre height between the first contact and the first apex.
  if (r.firstContactStep > 0) {
    const int end = r.apexes.empty() ? nSteps : r.apexes[0].step;
    for (int k = r.firstContactStep - 1; k <= end; ++k)
      if (std::isnan(r.minZFirstImpact) || r.z[k] < r.minZFirstImpact) {
        r.minZFirstImpact = r.z[k];
        r.tMinZ = k * kStep;
      }
    r.vzBeforeImpact = r.vz[r.firstContactStep - 1];
    for (int k = r.firstContactStep; k <= end; ++k)
      if (r.vz[k] > 0) {
        r.vzAfterImpact = r.vz[k];
        break;
      }
  }
  r.restZ = r.z[nSteps];
  r.disabledAtEnd = !dBodyIsEnabled(s.ball);
  return r;
}

// ---------------------------------------------------------------------------
// Experiment 2: roll
// ---------------------------------------------------------------------------
struct RollResult {
  double v0;
  double restZ;              // settled centre height before the push
  std::vector<double> dist;  // x travel at t = 0, 0.02, ..., 10 s
  double finalDist;
  double tDisabled;  // time the ball was auto-disabled (NaN if never)
};

RollResult RunRoll(double v0) {
  RollResult r;
  r.v0 = v0;
  Scene s;
  s.SettleBall(0, 0, kBallRadius, 1.0);
  const dReal* p = dBodyGetPosition(s.ball);
  const double x0 = p[0];
  r.restZ = p[2];
  dBodyEnable(s.ball);
  dBodySetLinearVel(s.ball, v0, 0, 0);
  dBodySetAngularVel(s.ball, 0, 0, 0);
  r.dist.push_back(0.0);
  r.tDisabled = NAN;
  for (int k = 1; k <= 500; ++k) {
    s.Cycle();
    r.dist.push_back(dBodyGetPosition(s.ball)[0] - x0);
    if (std::isnan(r.tDisabled) && !dBodyIsEnabled(s.ball)) r.tDisabled = k * kStep;
  }
  r.finalDist = r.dist.back();
  return r;
}

// ---------------------------------------------------------------------------
// Experiment 3: strike
// ---------------------------------------------------------------------------
enum Variant { kVariantA, kVariantB, kVariantC };
const char* VariantName(Variant v) { return v == kVariantA ? "A" : v == kVariantB ? "B" : "C"; }

struct StepLog {
  int step;  // steps since the striker was added
  double ballX, ballZ, ballVx, ballVz, ballWy;
  double footX, footVx;              // striker centre x and velocity after the step
  std::vector<ContactRec> contacts;  // contacts used by this step
};

struct StrikeResult {
  Variant variant;
  double vf, h, gapExtra;
  double ballRestZ;
  int firstContactStep = -1;            // first step using a striker-ball contact
  double firstDepth = NAN;              // deepest striker-ball penetration in that step
  double firstNx = NAN, firstNz = NAN;  // its normal (|nx| = 1: clean face hit)
  double vx3 = NAN, vz3 = NAN, speed3 = NAN, angle3 = NAN;  // after step k0 + 3
  double maxSpeed = NAN, maxVx = NAN, maxVz = NAN;          // over steps k0 .. k0 + 10
  int maxSpeedStep = -1;                                    // relative to k0
  int footContactSteps = 0;     // steps with a striker-ball contact (whole run)
  int footContactEpisodes = 0;  // separate runs of such steps (re-hits)
  int footContactStepsFirstEpisode = 0;
  double footVxAfter = NAN;                            // striker vx after step k0 + 3
  std::vector<double> vxAfter, vzAfter, footVxSeries;  // after steps k0 .. k0 + 10
  std::vector<StepLog> log;
};

// Runs one strike.  gapExtra lengthens the starting gap (phase-sensitivity
// runs); the nominal experiment uses 0.
StrikeResult RunStrike(Variant variant, double vf, double h, double gapExtra = 0.0) {
  StrikeResult r;
  r.variant = variant;
  r.vf = vf;
  r.h = h;
  r.gapExtra = gapExtra;
  Scene s;
  s.SettleBall(0, 0, kBallRadius, 1.0);
  const dReal* bp = dBodyGetPosition(s.ball);
  r.ballRestZ = bp[2];
  const double footX = bp[0] - kBallRadius - (kFootGap + gapExtra) - 0.5 * kFootX;
  s.AddFoot(variant == kVariantC ? kFootLightMass : kFootHeavyMass, footX, h);
  dBodyEnable(s.ball);

  const int nSteps = 100;  // 2 s
  bool inContact = false;
  for (int k = 1; k <= nSteps; ++k) {
    // Striker control (pre-physics, as an effector would do it).
    const bool noContactYet = (r.firstContactStep < 0);
    double vcmd = NAN;
    if (variant == kVariantA)
      vcmd = vf;
    else if (variant == kVariantB)
      vcmd = noContactYet ? vf : 0.0;
    else if (noContactYet)
      vcmd = vf;  // C: driven up to and including step k0, then free
    if (!std::isnan(vcmd)) {
      dBodyEnable(s.foot);
      dBodySetLinearVel(s.foot, vcmd, 0, 0);
      dBodySetAngularVel(s.foot, 0, 0, 0);
    }
    s.Cycle();

    const int nFoot = s.CountContacts(kPairFootBall);
    if (nFoot > 0) {
      ++r.footContactSteps;
      if (!inContact) ++r.footContactEpisodes;
      if (r.footContactEpisodes == 1) ++r.footContactStepsFirstEpisode;
      if (r.firstContactStep < 0) {
        r.firstContactStep = k;
        for (const auto& c : s.contacts)
          if (c.kind == kPairFootBall && (std::isnan(r.firstDepth) || c.depth > r.firstDepth)) {
            r.firstDepth = c.depth;
            r.firstNx = c.nx;
            r.firstNz = c.nz;
          }
      }
    }
    inContact = nFoot > 0;

    StepLog l;
    l.step = k;
    const dReal* p = dBodyGetPosition(s.ball);
    const dReal* v = dBodyGetLinearVel(s.ball);
    const dReal* w = dBodyGetAngularVel(s.ball);
    l.ballX = p[0];
    l.ballZ = p[2];
    l.ballVx = v[0];
    l.ballVz = v[2];
    l.ballWy = w[1];
    l.footX = dBodyGetPosition(s.foot)[0];
    l.footVx = dBodyGetLinearVel(s.foot)[0];
    l.contacts = s.contacts;
    r.log.push_back(l);

    if (r.firstContactStep > 0) {
      const int rel = k - r.firstContactStep;
      if (rel <= 10) {
        r.vxAfter.push_back(v[0]);
        r.vzAfter.push_back(v[2]);
        r.footVxSeries.push_back(l.footVx);
        const double sp = Norm3(v);
        if (std::isnan(r.maxSpeed) || sp > r.maxSpeed) {
          r.maxSpeed = sp;
          r.maxSpeedStep = rel;
        }
        if (std::isnan(r.maxVx) || v[0] > r.maxVx) r.maxVx = v[0];
        if (std::isnan(r.maxVz) || v[2] > r.maxVz) r.maxVz = v[2];
      }
      if (rel == 3) {
        r.vx3 = v[0];
        r.vz3 = v[2];
        r.speed3 = Norm3(v);
        r.angle3 = std::atan2(v[2], v[0]) * 180.0 / M_PI;
        r.footVxAfter = l.footVx;
      }
    }
  }
  return r;
}

// Phase sweep: the striker moves vf * dt per step, up to 0.12 m, which is more
// than the ball's diameter; how deep it already is when the first contact is
// detected depends on the start position modulo one step's travel, and it
// changes the outcome a lot (at large depths the ball centre is under or
// inside the box and the contact normal is vertical).  The sweep repeats a
// strike with the start gap lengthened by f * vf * dt, f = 0, 1/8, ..., 7/8.
const int kPhases = 8;

// A "clean" hit: at the first contact step the ball centre is still in front
// of the striker (penetration < radius) and the contact pushes it forward
// through the front face or its top edge (normal x > 0.5).
bool IsCleanHit(const StrikeResult& r) { return r.firstNx > 0.5 && r.firstDepth < kBallRadius; }

struct PhaseSummary {
  Variant variant;
  double vf, h;
  std::vector<StrikeResult> runs;
  double r3Mean, r3Min, r3Max, rMaxMean, rMaxMin, rMaxMax;  // all phases
  int nClean;                                               // number of clean hits (IsCleanHit)
  double r3MeanClean, rMaxMeanClean;
};

PhaseSummary RunPhaseSweep(Variant variant, double vf, double h) {
  PhaseSummary p;
  p.variant = variant;
  p.vf = vf;
  p.h = h;
  p.r3Mean = p.rMaxMean = p.r3MeanClean = p.rMaxMeanClean = 0;
  p.r3Min = p.rMaxMin = INFINITY;
  p.r3Max = p.rMaxMax = -INFINITY;
  p.nClean = 0;
  for (int i = 0; i < kPhases; ++i) {
    StrikeResult r = RunStrike(variant, vf, h, double(i) / kPhases * vf * kStep);
    const double r3 = r.speed3 / vf, rm = r.maxSpeed / vf;
    p.r3Mean += r3 / kPhases;
    p.rMaxMean += rm / kPhases;
    p.r3Min = std::min(p.r3Min, r3);
    p.r3Max = std::max(p.r3Max, r3);
    p.rMaxMin = std::min(p.rMaxMin, rm);
    p.rMaxMax = std::max(p.rMaxMax, rm);
    if (IsCleanHit(r)) {
      ++p.nClean;
      p.r3MeanClean += r3;
      p.rMaxMeanClean += rm;
    }
    r.log.clear();  // keep only the summary values
    p.runs.push_back(r);
  }
  p.r3MeanClean = p.nClean ? p.r3MeanClean / p.nClean : NAN;
  p.rMaxMeanClean = p.nClean ? p.rMaxMeanClean / p.nClean : NAN;
  return p;
}

// ---------------------------------------------------------------------------
// JSON output
// ---------------------------------------------------------------------------
std::string ContactsJson(const std::vector<ContactRec>& cs) {
  std::string s = "[";
  for (size_t i = 0; i < cs.size(); ++i) {
    s += (i ? "," : "");
    s += "{\"pair\":\"" +
         std::string(cs[i].kind == kPairBallGround ? "ball-ground" : "striker-ball") +
         "\",\"depth\":" + Num(cs[i].depth) + ",\"nx\":" + Num(cs[i].nx) +
         ",\"nz\":" + Num(cs[i].nz) + "}";
  }
  return s + "]";
}

std::string StrikeJson(const StrikeResult& r, bool withSeries) {
  std::string s = "{";
  s += "\"variant\":\"" + std::string(VariantName(r.variant)) + "\"";
  s += ",\"vf\":" + Num(r.vf) + ",\"h\":" + Num(r.h);
  if (r.gapExtra != 0) s += ",\"gap_extra\":" + Num(r.gapExtra);
  s += ",\"first_contact_step\":" + Fmt("%d", r.firstContactStep);
  s += ",\"first_contact_depth\":" + Num(r.firstDepth);
  s += ",\"first_contact_normal_xz\":[" + Num(r.firstNx) + "," + Num(r.firstNz) + "]";
  s += std::string(",\"clean\":") + (IsCleanHit(r) ? "true" : "false");
  s += ",\"vx3\":" + Num(r.vx3) + ",\"vz3\":" + Num(r.vz3) + ",\"speed3\":" + Num(r.speed3);
  s += ",\"angle3_deg\":" + Num(r.angle3) + ",\"ratio3\":" + Num(r.speed3 / r.vf);
  s += ",\"max_speed\":" + Num(r.maxSpeed) +
       ",\"max_speed_step_after_contact\":" + Fmt("%d", r.maxSpeedStep);
  s += ",\"max_vx\":" + Num(r.maxVx) + ",\"max_vz\":" + Num(r.maxVz);
  s += ",\"ratio_max\":" + Num(r.maxSpeed / r.vf);
  s += ",\"striker_vx3\":" + Num(r.footVxAfter);
  s += ",\"contact_steps\":" + Fmt("%d", r.footContactSteps);
  s += ",\"contact_steps_first_episode\":" + Fmt("%d", r.footContactStepsFirstEpisode);
  s += ",\"contact_episodes_2s\":" + Fmt("%d", r.footContactEpisodes);
  if (withSeries) {
    s += ",\"vx_after_k0\":" + NumArray(r.vxAfter) + ",\"vz_after_k0\":" + NumArray(r.vzAfter);
    s += ",\"striker_vx_after_k0\":" + NumArray(r.footVxSeries);
  }
  return s + "}";
}

}  // namespace

int main() {
  dInitODE2(0);

  // ------------------------------------------------------------ experiment 1
  const DropResult drop = RunDrop();

  // ------------------------------------------------------------ experiment 2
  const double v0s[] = {1, 2, 4, 8};
  std::vector<RollResult> rolls;
  for (double v0 : v0s) rolls.push_back(RunRoll(v0));

  // ------------------------------------------------------------ experiment 3
  const double vfs[] = {1, 2, 3, 4, 5, 6};
  // h = 0.042 centre hit, 0.03 and 0.02 as asked; 0.01 added (see report).
  const double hs[] = {0.042, 0.03, 0.02, 0.01};
  const Variant variants[] = {kVariantA, kVariantB, kVariantC};
  std::vector<StrikeResult> strikes;
  for (Variant var : variants)
    for (double h : hs)
      for (double vf : vfs) strikes.push_back(RunStrike(var, vf, h));

  // Phase sweep of every strike configuration (see RunPhaseSweep).
  std::vector<PhaseSummary> sweeps;
  for (Variant var : variants)
    for (double h : hs)
      for (double vf : vfs) sweeps.push_back(RunPhaseSweep(var, vf, h));

  // ------------------------------------------------------------ experiment 4
  const StrikeResult impact = RunStrike(kVariantA, 3.0, 0.042);

  // ================================================================= JSON
  std::string j = "{";
  j += "\"tool\":\"ball_ref\",\"ode_config\":\"" + std::string(dGetConfiguration()) + "\"";
  j += ",\"settings\":{\"dt\":" + Num(kStep) + ",\"gravity\":" + Num(kGravity) +
       ",\"world_cfm\":" + Num(kWorldCFM) + ",\"world_erp\":" + Num(kWorldERP) +
       ",\"surface_layer\":" + Num(kSurfaceLayer) + ",\"max_contacts\":" + Fmt("%d", kMaxContacts) +
       ",\"integrator\":\"dWorldStep\",\"auto_disable\":true" +
       ",\"ball\":{\"radius\":" + Num(kBallRadius) + ",\"mass\":" + Num(kBallMass) +
       ",\"linear_drag\":" + Num(kBallLinearDrag) + ",\"angular_drag\":" + Num(kBallAngularDrag) +
       "}" +
       ",\"ball_ground\":{\"soft_erp\":0.35,\"soft_cfm\":0.05,\"bounce\":0.8,\"bounce_vel\":0.8,"
       "\"slip\":0.3025,\"mu\":\"inf\"}" +
       ",\"striker_ball\":{\"soft_erp\":0.55,\"soft_cfm\":0.02505,\"bounce\":0.8,\"bounce_vel\":0."
       "8,\"slip\":0.3025,\"mu\":\"inf\"}" +
       ",\"striker\":{\"size\":[0.08,0.16,0.03],\"gap\":" + Num(kFootGap) +
       ",\"heavy_mass\":" + Num(kFootHeavyMass) + ",\"light_mass\":" + Num(kFootLightMass) + "}}";

  // Drop.
  {
    std::vector<double> z2(drop.z.begin(), drop.z.begin() + 101);
    j += ",\"drop\":{\"z0\":1.0,\"z_first_2s\":" + NumArray(z2);
    j += ",\"first_ground_contact_step\":" + Fmt("%d", drop.firstContactStep);
    j += ",\"vz_before_impact\":" + Num(drop.vzBeforeImpact) +
         ",\"vz_after_impact\":" + Num(drop.vzAfterImpact);
    j += ",\"min_z_first_impact\":" + Num(drop.minZFirstImpact) + ",\"t_min_z\":" + Num(drop.tMinZ);
    j += ",\"apexes\":[";
    for (size_t i = 0; i < drop.apexes.size(); ++i) {
      const Apex& a = drop.apexes[i];
      j += (i ? "," : "") + Fmt("{\"z\":%s,\"t\":%s,\"z_fit\":%s,\"t_fit\":%s}", Num(a.z).c_str(),
                                Num(a.t).c_str(), Num(a.zFit).c_str(), Num(a.tFit).c_str());
    }
    j += "],\"rest_z_3s\":" + Num(drop.restZ) +
         ",\"disabled_at_3s\":" + (drop.disabledAtEnd ? "true" : "false");
    j += ",\"server\":{\"apex_z\":[0.387,0.187,0.0995],\"apex_t\":[0.73,1.19,1.5],\"min_z_first_"
         "impact\":-0.024,\"rest_z\":0.04028}}";
  }

  // Roll.
  const double rollRef[] = {0.142, 0.244, 0.327, 0.394, 0.448, 0.492, 0.527, 0.556, 0.579, 0.598};
  {
    j += ",\"roll\":{\"runs\":[";
    for (size_t i = 0; i < rolls.size(); ++i) {
      const RollResult& r = rolls[i];
      j += (i ? "," : "") +
           Fmt("{\"v0\":%s,\"rest_z\":%s,\"dist_10s\":%s,\"dist_per_v0\":%s,\"t_disabled\":%s}",
               Num(r.v0).c_str(), Num(r.restZ).c_str(), Num(r.finalDist).c_str(),
               Num(r.finalDist / r.v0).c_str(), Num(r.tDisabled).c_str());
    }
    j += "],\"v1_profile\":[";
    for (int i = 1; i <= 10; ++i)
      j +=
          (i > 1 ? "," : "") + Fmt("{\"t\":%s,\"dist\":%s,\"server\":%s}", Num(0.2 * i).c_str(),
                                   Num(rolls[0].dist[10 * i]).c_str(), Num(rollRef[i - 1]).c_str());
    // Distance after every step for the first 2.2 s (index k = after step k).
    std::vector<double> d(rolls[0].dist.begin(), rolls[0].dist.begin() + 111);
    j += "],\"v1_dist_per_step\":" + NumArray(d);
    j += ",\"server\":{\"dist_per_v0\":0.677}}";
  }

  // Strike.
  j += ",\"strike\":{\"ball_rest_z\":" + Num(strikes[0].ballRestZ) +
       ",\"definition\":\"k0 = first step using a striker-ball contact; *3 = ball state after step "
       "k0+3; "
       "max over steps k0..k0+10\",\"results\":[";
  for (size_t i = 0; i < strikes.size(); ++i) j += (i ? "," : "") + StrikeJson(strikes[i], true);
  j +=
      "],\"phase_sweep\":{\"definition\":\"start gap 0.10 + f*vf*dt, f = i/8; clean = at the first "
      "contact the ball centre is in front of the striker (depth < radius) and the normal x > "
      "0.5\",\"configs\":[";
  for (size_t i = 0; i < sweeps.size(); ++i) {
    const PhaseSummary& p = sweeps[i];
    j += (i ? "," : "") + Fmt("{\"variant\":\"%s\",\"vf\":%s,\"h\":%s", VariantName(p.variant),
                              Num(p.vf).c_str(), Num(p.h).c_str());
    j += ",\"ratio3_mean\":" + Num(p.r3Mean) + ",\"ratio3_min\":" + Num(p.r3Min) +
         ",\"ratio3_max\":" + Num(p.r3Max);
    j += ",\"ratio_max_mean\":" + Num(p.rMaxMean) + ",\"ratio_max_min\":" + Num(p.rMaxMin) +
         ",\"ratio_max_max\":" + Num(p.rMaxMax);
    j += ",\"n_clean\":" + Fmt("%d", p.nClean) + ",\"ratio3_mean_clean\":" + Num(p.r3MeanClean) +
         ",\"ratio_max_mean_clean\":" + Num(p.rMaxMeanClean) + ",\"runs\":[";
    for (size_t q = 0; q < p.runs.size(); ++q) j += (q ? "," : "") + StrikeJson(p.runs[q], true);
    j += "]}";
  }
  j += "]}}";

  // Impact log: steps k0-2 .. k0+4 of the centre hit at vf = 3 (variant A).
  j +=
      ",\"impact_log_A_vf3_centre\":{\"first_contact_step\":" + Fmt("%d", impact.firstContactStep) +
      ",\"steps\":[";
  bool firstRow = true;
  for (const auto& l : impact.log) {
    const int rel = l.step - impact.firstContactStep;
    if (rel < -2 || rel > 4) continue;
    j += (firstRow ? "" : ",");
    firstRow = false;
    j +=
        Fmt("{\"step\":%d,\"rel\":%d,\"t\":%s,\"ball_x\":%s,\"ball_z\":%s,\"ball_vx\":%s,\"ball_"
            "vz\":%s,"
            "\"ball_wy\":%s,\"striker_x\":%s,\"striker_front_x\":%s,\"gap\":%s,\"contacts\":",
            l.step, rel, Num(l.step * kStep).c_str(), Num(l.ballX).c_str(), Num(l.ballZ).c_str(),
            Num(l.ballVx).c_str(), Num(l.ballVz).c_str(), Num(l.ballWy).c_str(),
            Num(l.footX).c_str(), Num(l.footX + 0.5 * kFootX).c_str(),
            Num(l.ballX - kBallRadius - (l.footX + 0.5 * kFootX)).c_str());
    j += ContactsJson(l.contacts) + "}";
  }
  j += "]}}";
  printf("%s\n", j.c_str());

  // ================================================================= table
  FILE* e = stderr;
  fprintf(e, "ODE: %s\n\n", dGetConfiguration());
  fprintf(e, "== 1. Drop from z = 1.0 ==\n");
  fprintf(
      e,
      "first ground contact at step %d (t = %.2f s), vz before %.3f, first vz > 0 after %.3f m/s\n",
      drop.firstContactStep, drop.firstContactStep * kStep, drop.vzBeforeImpact,
      drop.vzAfterImpact);
  fprintf(e, "min centre z at first impact: %.4f (t = %.2f)   server: -0.024\n",
          drop.minZFirstImpact, drop.tMinZ);
  const double apexRefZ[] = {0.387, 0.187, 0.0995}, apexRefT[] = {0.73, 1.19, 1.5};
  fprintf(e, "%-6s %9s %7s %9s %7s   %9s %7s\n", "apex", "z", "t", "z_fit", "t_fit", "server z",
          "t");
  for (size_t i = 0; i < drop.apexes.size(); ++i)
    fprintf(e, "%-6zu %9.4f %7.2f %9.4f %7.3f   %9.4f %7.2f\n", i + 1, drop.apexes[i].z,
            drop.apexes[i].t, drop.apexes[i].zFit, drop.apexes[i].tFit, apexRefZ[i], apexRefT[i]);
  fprintf(e, "rest z after 3 s: %.5f (disabled: %s)   server: 0.04028\n\n", drop.restZ,
          drop.disabledAtEnd ? "yes" : "no");

  fprintf(e, "== 2. Roll ==\n");
  fprintf(e, "%6s %10s %10s %12s\n", "v0", "dist 10 s", "dist/v0", "t_disabled");
  for (const auto& r : rolls)
    fprintf(e, "%6.1f %10.4f %10.4f %12.2f\n", r.v0, r.finalDist, r.finalDist / r.v0, r.tDisabled);
  fprintf(e,
          "server: 0.677 per m/s\nv0 = 1 profile (d(t+dt): distance one step later):\n"
          "%6s %8s %8s %8s %9s %8s\n",
          "t", "d(t)", "server", "diff", "d(t+dt)", "diff");
  for (int i = 1; i <= 10; ++i)
    fprintf(e, "%6.1f %8.4f %8.3f %+8.4f %9.4f %+8.4f\n", 0.2 * i, rolls[0].dist[10 * i],
            rollRef[i - 1], rolls[0].dist[10 * i] - rollRef[i - 1], rolls[0].dist[10 * i + 1],
            rolls[0].dist[10 * i + 1] - rollRef[i - 1]);

  fprintf(e, "\n== 3. Strike (ball rest z %.5f); ratio = |v_ball(k0+3)| / vf ==\n",
          strikes[0].ballRestZ);
  fprintf(e, "%3s %6s %4s %4s %7s %5s %8s %8s %8s %7s %7s %8s %6s %4s %4s\n", "var", "h", "vf",
          "k0", "depth0", "nx0", "vx3", "vz3", "speed3", "angle", "ratio3", "maxspd", "r_max",
          "cst", "eps");
  for (const auto& r : strikes)
    fprintf(e,
            "%3s %6.3f %4.0f %4d %7.4f %5.2f %8.3f %8.3f %8.3f %7.2f %7.3f %8.3f %6.3f %4d %4d\n",
            VariantName(r.variant), r.h, r.vf, r.firstContactStep, r.firstDepth, r.firstNx, r.vx3,
            r.vz3, r.speed3, r.angle3, r.speed3 / r.vf, r.maxSpeed, r.maxSpeed / r.vf,
            r.footContactStepsFirstEpisode, r.footContactEpisodes);
  fprintf(e,
          "(depth0, nx0 = deepest striker-ball penetration in step k0 and its normal x; cst = "
          "contact steps of the first "
          "episode; eps = separate contact episodes in 2 s)\n");

  fprintf(e,
          "\n== 3b. Strike summary: ratio = |v_ball(k0+3)| / vf ==\n"
          "cell: nominal-gap value | mean of the clean hits over %d start phases (n clean) "
          "[min..max over all phases]\n",
          kPhases);
  // one table per ratio: the nominal-gap run's speed and the sweep's statistics of it
  auto table = [&](double StrikeResult::*speed, double PhaseSummary::*mean,
                   double PhaseSummary::*lo, double PhaseSummary::*hi) {
    for (Variant var : variants)
      for (double h : hs) {
        fprintf(e, "%s h=%.3f:", VariantName(var), h);
        for (const auto& p : sweeps) {
          if (p.variant != var || p.h != h) continue;
          const StrikeResult* nom = nullptr;
          for (const auto& r : strikes)
            if (r.variant == var && r.h == h && r.vf == p.vf) nom = &r;
          fprintf(e, "  vf%.0f %.2f|%.2f(%d)[%.2f..%.2f]", p.vf, nom->*speed / p.vf, p.*mean,
                  p.nClean, p.*lo, p.*hi);
        }
        fprintf(e, "\n");
      }
  };
  table(&StrikeResult::speed3, &PhaseSummary::r3MeanClean, &PhaseSummary::r3Min,
        &PhaseSummary::r3Max);
  fprintf(e, "\nSame with the max ball speed over steps k0..k0+10 / vf:\n");
  table(&StrikeResult::maxSpeed, &PhaseSummary::rMaxMeanClean, &PhaseSummary::rMaxMin,
        &PhaseSummary::rMaxMax);

  fprintf(e, "\n== 4. Impact log, variant A, centre hit, vf = 3 (k0 = step %d) ==\n",
          impact.firstContactStep);
  fprintf(e, "%4s %4s %9s %8s %8s %9s %9s  contacts (pair: depth)\n", "step", "rel", "ball_x",
          "ball_vx", "ball_vz", "strk_x", "gap");
  for (const auto& l : impact.log) {
    const int rel = l.step - impact.firstContactStep;
    if (rel < -2 || rel > 4) continue;
    fprintf(e, "%4d %4d %9.5f %8.4f %8.4f %9.5f %9.5f ", l.step, rel, l.ballX, l.ballVx, l.ballVz,
            l.footX, l.ballX - kBallRadius - (l.footX + 0.5 * kFootX));
    for (const auto& c : l.contacts)
      fprintf(e, " %s: %.5f", c.kind == kPairBallGround ? "grd" : "strk", c.depth);
    fprintf(e, "\n");
  }

  dCloseODE();
  return 0;
}
