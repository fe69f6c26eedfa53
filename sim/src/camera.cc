#include "trackgym/sim/camera.h"

#include <GL/gl.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace trackgym::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGroundHalfSize = 500.0;  // m; beyond any geofence
constexpr double kGroundTile = 2.0;        // m per checker cell

void Color(const Eigen::Vector3f& c) { glColor3f(c.x(), c.y(), c.z()); }

void UnitCube() {
  static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const float v[6][4][3] = {
      {{.5f, -.5f, -.5f}, {.5f, .5f, -.5f}, {.5f, .5f, .5f}, {.5f, -.5f, .5f}},
      {{-.5f, -.5f, -.5f}, {-.5f, -.5f, .5f}, {-.5f, .5f, .5f}, {-.5f, .5f, -.5f}},
      {{-.5f, .5f, -.5f}, {-.5f, .5f, .5f}, {.5f, .5f, .5f}, {.5f, .5f, -.5f}},
      {{-.5f, -.5f, -.5f}, {.5f, -.5f, -.5f}, {.5f, -.5f, .5f}, {-.5f, -.5f, .5f}},
      {{-.5f, -.5f, .5f}, {.5f, -.5f, .5f}, {.5f, .5f, .5f}, {-.5f, .5f, .5f}},
      {{-.5f, -.5f, -.5f}, {-.5f, .5f, -.5f}, {.5f, .5f, -.5f}, {.5f, -.5f, -.5f}}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glNormal3fv(n[f]);
    for (int k = 0; k < 4; ++k) glVertex3fv(v[f][k]);
  }
  glEnd();
}

// Vertical cylinder of radius 1 and height 1 centred at the origin.
void UnitCylinder(int slices = 16) {
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= slices; ++i) {
    const double a = 2 * kPi * i / slices;
    glNormal3d(std::cos(a), std::sin(a), 0);
    glVertex3d(std::cos(a), std::sin(a), 0.5);
    glVertex3d(std::cos(a), std::sin(a), -0.5);
  }
  glEnd();
  for (double z : {0.5, -0.5}) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0, 0, z > 0 ? 1 : -1);
    glVertex3d(0, 0, z);
    for (int i = 0; i <= slices; ++i) {
      const double a = 2 * kPi * (z > 0 ? i : slices - i) / slices;
      glVertex3d(std::cos(a), std::sin(a), z);
    }
    glEnd();
  }
}

void UnitSphere(int stacks = 8, int slices = 12) {
  for (int i = 0; i < stacks; ++i) {
    const double t0 = kPi * i / stacks - kPi / 2, t1 = kPi * (i + 1) / stacks - kPi / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double p = 2 * kPi * j / slices;
      for (double t : {t1, t0}) {
        const double x = std::cos(t) * std::cos(p), y = std::cos(t) * std::sin(p), z = std::sin(t);
        glNormal3d(x, y, z);
        glVertex3d(x, y, z);
      }
    }
    glEnd();
  }
}

void DrawObstacle(const Obstacle& o) {
  glPushMatrix();
  glTranslated(o.center.x(), o.center.y(), o.center.z());
  Color(o.color);
  switch (o.shape) {
    case ShapeKind::kBox:
      glRotated(o.yaw * 180 / kPi, 0, 0, 1);
      glScaled(o.size.x(), o.size.y(), o.size.z());
      UnitCube();
      break;
    case ShapeKind::kCylinder:
      glScaled(o.size.x(), o.size.x(), o.size.z());
      UnitCylinder();
      break;
    case ShapeKind::kSphere:
      glScaled(o.size.x(), o.size.x(), o.size.x());
      UnitSphere();
      break;
  }
  glPopMatrix();
}

void Box(double cx, double cy, double cz, double sx, double sy, double sz, double yaw_deg = 0) {
  glPushMatrix();
  glTranslated(cx, cy, cz);
  glRotated(yaw_deg, 0, 0, 1);
  glScaled(sx, sy, sz);
  UnitCube();
  glPopMatrix();
}

void CheckGl(const char* where) {
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    spdlog::error("OpenGL error 0x{:x} in {}", static_cast<unsigned>(e), where);
  }
}

}  // namespace

RgbdCamera::RgbdCamera(const CameraConfig& config, double target_size)
    : config_(config),
      target_size_(target_size),
      color_buffer_(static_cast<size_t>(config.width) * config.height * config.supersampling *
                    config.supersampling * 4),
      depth_buffer_(static_cast<size_t>(config.width) * config.height * config.supersampling *
                    config.supersampling) {
  // llvmpipe's worker threads cost more than they give at these image sizes
  // (measured: 1828 vs 2473 steps/s at 90×256); a user's setting wins.
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context_ == nullptr) throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
  MakeCurrent();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // no culling: room walls are seen from inside
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat ambient[] = {0.45f, 0.45f, 0.5f, 1}, diffuse[] = {0.7f, 0.7f, 0.65f, 1};
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glShadeModel(GL_SMOOTH);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glClearColor(0.55f, 0.72f, 0.92f, 1.0f);  // sky
  BuildGroundTexture();
  scene_list_ = glGenLists(1);
  SetScene(Scene{});
  CheckGl("camera setup");
}

RgbdCamera::~RgbdCamera() {
  MakeCurrent();
  glDeleteLists(scene_list_, 1);
  glDeleteTextures(1, &ground_texture_);
  OSMesaDestroyContext(context_);
}

void RgbdCamera::MakeCurrent() {
  if (!OSMesaMakeCurrent(context_, color_buffer_.data(), GL_UNSIGNED_BYTE, config_.width * config_.supersampling,
                         config_.height * config_.supersampling)) {
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
}

void RgbdCamera::BuildGroundTexture() {
  // 8×8 checker cells with a little per-cell variation: motion shows on the ground.
  constexpr int kSize = 64, kCells = 8;
  std::vector<uint8_t> texels(kSize * kSize * 3);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const int cx = x * kCells / kSize, cy = y * kCells / kSize;
      const bool dark = (cx + cy) % 2 == 0;
      const int jitter = ((cx * 37 + cy * 91) % 17) - 8;
      uint8_t* t = &texels[(y * kSize + x) * 3];
      t[0] = static_cast<uint8_t>((dark ? 88 : 128) + jitter);
      t[1] = static_cast<uint8_t>((dark ? 112 : 156) + jitter);
      t[2] = static_cast<uint8_t>((dark ? 70 : 96) + jitter);
    }
  }
  glGenTextures(1, &ground_texture_);
  glBindTexture(GL_TEXTURE_2D, ground_texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, kSize, kSize, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
}

void RgbdCamera::SetScene(const Scene& scene) {
  MakeCurrent();
  glNewList(scene_list_, GL_COMPILE);
  // Ground: one textured quad, lit from above.
  const double repeat = kGroundHalfSize / (kGroundTile * 8);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, ground_texture_);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glNormal3d(0, 0, 1);
  glTexCoord2d(-repeat, -repeat);
  glVertex3d(-kGroundHalfSize, -kGroundHalfSize, 0);
  glTexCoord2d(repeat, -repeat);
  glVertex3d(kGroundHalfSize, -kGroundHalfSize, 0);
  glTexCoord2d(repeat, repeat);
  glVertex3d(kGroundHalfSize, kGroundHalfSize, 0);
  glTexCoord2d(-repeat, repeat);
  glVertex3d(-kGroundHalfSize, kGroundHalfSize, 0);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  for (const Obstacle& o : scene.obstacles) DrawObstacle(o);
  glEndList();
  CheckGl("scene");
}

void RgbdCamera::DrawTarget(const Eigen::Vector3d& p, double yaw) const {
  const double s = target_size_;
  const double r = 0.21 * s;  // rotor centre offset along x and y
  glPushMatrix();
  glTranslated(p.x(), p.y(), p.z());
  glRotated(yaw * 180 / kPi, 0, 0, 1);
  glColor3f(0.85f, 0.1f, 0.1f);  // red body
  Box(0, 0, 0, 0.3 * s, 0.25 * s, 0.14 * s);
  glColor3f(0.08f, 0.08f, 0.08f);  // black arms
  Box(0, 0, 0.02 * s, 0.62 * s, 0.05 * s, 0.04 * s, 45);
  Box(0, 0, 0.02 * s, 0.62 * s, 0.05 * s, 0.04 * s, -45);
  glColor3f(1.0f, 0.82f, 0.1f);  // yellow rotor discs
  for (double x : {-r, r}) {
    for (double y : {-r, r}) {
      glPushMatrix();
      glTranslated(x, y, 0.06 * s);
      glScaled(0.17 * s, 0.17 * s, 0.02 * s);
      UnitCylinder(12);
      glPopMatrix();
    }
  }
  glPopMatrix();
}

void RgbdCamera::Render(const Eigen::Isometry3d& camera_pose, const Eigen::Vector3d& target_position,
                        double target_yaw, RgbdFrame* frame) {
  MakeCurrent();
  const int w = config_.width, h = config_.height, ss = config_.supersampling;
  const int sw = w * ss, sh = h * ss;  // the rendered samples
  const double n = config_.near_clip, f = config_.max_depth;
  glViewport(0, 0, sw, sh);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double right = n * std::tan(config_.horizontal_fov_deg * kPi / 360.0);
  const double top = right * h / w;
  glFrustum(-right, right, -top, top, n, f);

  // Camera frame (x forward, y left, z up) → GL eye frame (x right, y up, −z forward).
  Eigen::Matrix4d camera_to_eye;
  camera_to_eye << 0, -1, 0, 0,
                   0, 0, 1, 0,
                   -1, 0, 0, 0,
                   0, 0, 0, 1;
  const Eigen::Matrix4d view = camera_to_eye * camera_pose.inverse().matrix();
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());  // Eigen is column-major, as GL wants
  const GLfloat sun[] = {0.35f, 0.5f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, sun);

  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glCallList(scene_list_);
  DrawTarget(target_position, target_yaw);
  glReadPixels(0, 0, sw, sh, GL_DEPTH_COMPONENT, GL_FLOAT, depth_buffer_.data());
  glFinish();
  CheckGl("render");

  frame->width = w;
  frame->height = h;
  frame->rgb.resize(static_cast<size_t>(w) * h * 3);
  frame->depth.resize(static_cast<size_t>(w) * h);
  const int samples = ss * ss;
  for (int row = 0; row < h; ++row) {
    // GL's first row is the bottom one: pixel row `row` is sample rows [gl_row0, gl_row0 + ss).
    const int gl_row0 = (h - 1 - row) * ss;
    for (int col = 0; col < w; ++col) {
      int sum[3] = {0, 0, 0};
      float nearest = 1.0f;  // in depth-buffer units, monotonic in distance
      for (int dy = 0; dy < ss; ++dy) {
        for (int dx = 0; dx < ss; ++dx) {
          const size_t src = static_cast<size_t>(gl_row0 + dy) * sw + col * ss + dx;
          const uint8_t* c = &color_buffer_[src * 4];
          for (int k = 0; k < 3; ++k) sum[k] += c[k];
          nearest = std::min(nearest, depth_buffer_[src]);
        }
      }
      const size_t dst = static_cast<size_t>(row) * w + col;
      for (int k = 0; k < 3; ++k) frame->rgb[dst * 3 + k] = static_cast<uint8_t>((sum[k] + samples / 2) / samples);
      const double ndc = 2.0 * nearest - 1.0;
      const double z = 2.0 * n * f / (f + n - ndc * (f - n));
      frame->depth[dst] = static_cast<float>(std::min(z, f));
    }
  }
}

}  // namespace trackgym::sim
