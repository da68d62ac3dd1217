// MuJoCo loads its OpenGL functions once per process, from the first
// GetProcAddress it finds among the process's global symbols, EGL's before
// OSMesa's. This file is its own executable so that its one test makes the
// process's first context: with libEGL loaded globally, as a GUI toolkit or a
// Python module may do, the renderer must still draw through OSMesa.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "render/stereo_renderer.hpp"

namespace {

using namespace oac::render;

constexpr int kWidth = 160, kHeight = 120;

// A red box filling the middle of both cameras' view over a grey floor.
const char* kSceneXml = R"(<mujoco model="gl_loader">
  <visual><global offwidth="160" offheight="120"/></visual>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom type="plane" size="2 2 0.01" rgba="0.5 0.5 0.5 1"/>
    <geom type="box" size="0.2 0.2 0.05" pos="0 0 0.05" rgba="1 0 0 1"/>
    <body name="rig" pos="0 0 1.2">
      <camera name="rig_left" pos="-0.06 0 0" fovy="45"/>
      <camera name="rig_right" pos="0.06 0 0" fovy="45"/>
    </body>
  </worldbody>
</mujoco>
)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

TEST(GlLoader, DrawsThroughOsmesaWhenLibEglIsLoadedToo) {
  // Without libEGL on the machine there is nothing to get wrong.
  void* egl = dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL);
  if (!egl) GTEST_SKIP() << "no libEGL.so.1: " << dlerror();
  ASSERT_NE(dlsym(RTLD_DEFAULT, "eglGetProcAddress"), nullptr);

  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  ASSERT_EQ(mj_addBufferVFS(vfs.get(), "gl_loader.xml", kSceneXml, static_cast<int>(std::string(kSceneXml).size())), 0);
  char error[1000] = "";
  std::unique_ptr<mjModel, ModelDeleter> m(mj_loadXML("gl_loader.xml", vfs.get(), error, sizeof error));
  mj_deleteVFS(vfs.get());
  ASSERT_TRUE(m) << error;
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());

  // With EGL's entry points MuJoCo stops the process in mjr_makeContext
  // ("gladLoadGL error"); with OSMesa's it draws the box.
  StereoRenderer renderer(m.get(), "rig", kWidth, kHeight);
  const StereoFrame frame = renderer.render(d.get());
  // Red well above green and blue (the headlight's specular adds some of both).
  const cv::Vec3i centre = frame.left.at<cv::Vec3b>(kHeight / 2, kWidth / 2);  // BGR
  EXPECT_GT(centre[2], centre[1] + 80) << "the box is not red: " << centre;
  EXPECT_GT(centre[2], centre[0] + 80) << "the box is not red: " << centre;
  EXPECT_GT(frame.left_depth.at<float>(kHeight / 2, kWidth / 2), 1.0f);
  EXPECT_LT(frame.left_depth.at<float>(kHeight / 2, kWidth / 2), 1.2f);
}

}  // namespace
