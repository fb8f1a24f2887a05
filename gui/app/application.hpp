#pragma once
namespace quatviz::gui {
/// Opens the window on the scene file named by the first argument, or on the default scene.
/// Exits 2 with a one-line message when there is no display or the argument is not a scene.
int runApplication(int argc, char** argv);
/// Sets what QApplication and QVTKOpenGLNativeWidget need before the application is made.
void prepareApplication();
}  // namespace quatviz::gui
