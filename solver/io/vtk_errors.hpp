#pragma once
// VTK reports errors by printing them and carrying on: an observer of the ErrorEvent keeps the
// first message instead (VTK then prints nothing), for the caller to throw with the file named.
#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>

#include <string>

namespace ft::io {

class VtkErrorCatcher : public vtkCommand {
 public:
  static VtkErrorCatcher* New() { return new VtkErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (message.empty() && data) message = static_cast<const char*>(data);
  }
  // Observes the algorithm and its executive (which reports the algorithm's failure again).
  void watch(vtkAlgorithm* a) {
    a->AddObserver(vtkCommand::ErrorEvent, this);
    a->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
  }
  std::string message;
};

}  // namespace ft::io
