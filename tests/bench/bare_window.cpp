// The window start-up benchmark's baseline: the least a VTK program can do to show a figure on
// screen -- open one window and draw one sphere. Prints the wall-clock time (ns since the epoch)
// when the frame is drawn, so that the caller can subtract the time it started the process.
//   bare_window
#include "sphere_renderer.hpp"
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <chrono>
#include <iostream>

int main() {
  vtkSmartPointer<vtkRenderer> renderer = sphereRenderer();
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(1500, 950);
  window->Render();
  std::cout << std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count()
            << '\n';
  return 0;
}
