// The subdirectory consumer's program (configured, not built, by the package test).
#include "atmosphere/params.h"
#include "atmosphere/version.h"

int main() { return atmosphere::validate(atmosphere::earth_preset()).ok() ? 0 : 1; }
