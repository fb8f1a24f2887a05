#pragma once
// The benchmarks' baselines all draw the same thing: one sphere on white, the least a figure is.
#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

/// A renderer of one sphere on white; `resolution` (theta and phi), or VTK's default when 0.
inline vtkSmartPointer<vtkRenderer> sphereRenderer(int resolution = 0) {
  vtkNew<vtkSphereSource> sphere;
  if (resolution > 0) sphere->SetThetaResolution(resolution), sphere->SetPhiResolution(resolution);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  return renderer;
}
