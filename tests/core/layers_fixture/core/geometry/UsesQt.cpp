// Planted: Qt in core.
#include <QObject>
