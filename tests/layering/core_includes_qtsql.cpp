// Layering probe: must NOT compile (tests/layering/CMakeLists.txt).
#include <QSqlDatabase>

int layeringProbe() { return 0; }
