#include <cstdio>
int main() { std::puts("vgr-operator"); return 0; }
