// bend-detect as a stage of scanpath-paths: its main.cpp without the main() function.
#define SCANPATH_IN_CHAIN
#include "../bend-detect/main.cpp"
