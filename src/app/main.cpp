#include "app/commands.hpp"

int main(int argc, char** argv) { return oac::app::main_entry(argc, argv); }
