// Layering probe: must NOT compile (tests/layering/CMakeLists.txt).
#include <vtkObject.h>

int layeringProbe() { return 0; }
