#include <iostream>
int main() { std::cout << "jawsim\n"; return 0; }
