// Layering probe: must NOT compile (tests/layering/CMakeLists.txt).
#include <QObject>

int layeringProbe() { return 0; }
