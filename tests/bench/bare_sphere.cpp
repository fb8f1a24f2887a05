// The render benchmark's baseline: the least a VTK program can do to put a figure in a file --
// one sphere, offscreen, captured and written as PNG.
//   bare_sphere OUT.png WIDTH HEIGHT
#include "sphere_renderer.hpp"
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  vtkSmartPointer<vtkRenderer> renderer = sphereRenderer();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(8);
  window->AddRenderer(renderer);
  window->SetSize(std::atoi(argv[2]), std::atoi(argv[3]));
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->Write();
  return 0;
}
