// mj_strike.cc - the strike experiment of ball_ref.cc (ODE) on MuJoCo, with the ball contact
// of ksobi's embedded world (sim::PhysicsConfig: ball solref 0.04 / 0.15, 4 sub-steps of 5 ms
// per 0.02 s cycle, Euler, Newton, elliptic cones). A 1000 kg box "foot" (0.08 x 0.16 x 0.03 m)
// moving at a constant speed vf hits the resting ball; printed: the ball's speed three cycles
// after the first contact and its ratio to vf, to compare with ball_ref's variant A.
// Build: g++ -O2 -o mj_strike mj_strike.cc -lmujoco   Run: ./mj_strike [timeconst dampratio]
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  const double timeconst = argc > 1 ? std::atof(argv[1]) : 0.04;
  const double dampratio = argc > 2 ? std::atof(argv[2]) : 0.15;
  std::printf("ball solref %g %g: ball speed 3 cycles after the first contact / foot speed\n",
              timeconst, dampratio);
  for (double h : {0.042, 0.02}) {
    for (double vf : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) {
      char xml[2048];
      std::snprintf(
          xml, sizeof xml,
          "<mujoco><option timestep=\"0.005\" integrator=\"Euler\" cone=\"elliptic\" "
          "solver=\"Newton\" "
          "iterations=\"50\" tolerance=\"1e-8\" gravity=\"0 0 -9.81\"/><worldbody>"
          "<geom type=\"plane\" size=\"0 0 1\" friction=\"1 0.005 0.0001\" solref=\"0.02 1\"/>"
          "<body pos=\"0 0 0.042\"><freejoint/><geom type=\"sphere\" size=\"0.042\" mass=\"0.026\" "
          "priority=\"1\" friction=\"1 0.005 0.0001\" solref=\"%g %g\"/></body>"
          "<body pos=\"-0.182 0 %g\"><joint type=\"slide\" axis=\"1 0 0\"/><geom type=\"box\" "
          "size=\"0.04 0.08 0.015\" mass=\"1000\" friction=\"2 0.005 0.0001\"/></body>"
          "</worldbody></mujoco>",
          timeconst, dampratio, h);
      mjVFS vfs;
      mj_defaultVFS(&vfs);
      mj_makeEmptyFileVFS(&vfs, "strike.xml", static_cast<int>(std::strlen(xml)));
      std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "strike.xml")], xml, std::strlen(xml));
      char err[1000] = "";
      mjModel* m = mj_loadXML("strike.xml", &vfs, err, sizeof err);
      if (!m) {
        std::fprintf(stderr, "%s\n", err);
        return 1;
      }
      mjData* d = mj_makeData(m);
      for (int i = 0; i < 200; ++i) {  // the ball settles for 1 s, the foot waits
        d->qvel[6] = 0;
        mj_step(m, d);
      }
      int first = -1;
      double vx = 0, vz = 0;
      for (int c = 0; c < 100; ++c) {
        for (int s = 0; s < 4; ++s) {
          d->qvel[6] = vf;
          mj_step(m, d);
        }
        if (first < 0 && std::hypot(d->qvel[0], d->qvel[2]) > 0.05) first = c;
        if (first >= 0 && c == first + 3) {
          vx = d->qvel[0];
          vz = d->qvel[2];
          break;
        }
      }
      const double speed = std::hypot(vx, vz);
      std::printf("  h %.3f vf %.0f: speed %.2f m/s (launch %.1f deg), ratio %.2f\n", h, vf, speed,
                  std::atan2(vz, vx) * 180 / M_PI, speed / vf);
      mj_deleteData(d);
      mj_deleteModel(m);
      mj_deleteVFS(&vfs);
    }
  }
  return 0;
}
