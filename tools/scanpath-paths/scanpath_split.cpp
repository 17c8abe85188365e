// scanpath-split as a stage of scanpath-paths: its main.cpp without the main() function.
#define SCANPATH_IN_CHAIN
#include "../scanpath-split/main.cpp"
