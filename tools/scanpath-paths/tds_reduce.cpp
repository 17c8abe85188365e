// tds-reduce as a stage of scanpath-paths: its main.cpp without the main() function.
#define SCANPATH_IN_CHAIN
#include "../tds-reduce/main.cpp"
