// path-filter as a stage of scanpath-paths: its main.cpp without the main() function.
#define SCANPATH_IN_CHAIN
#include "../path-filter/main.cpp"
