// Layering probe: must NOT compile (tests/layering/CMakeLists.txt).
#include <QWidget>

int layeringProbe() { return 0; }
