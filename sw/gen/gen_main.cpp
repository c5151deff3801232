// eslam-gen: writes the tables shared by RTL and software into a source tree.
//   eslam-gen SOURCE_DIR    writes SOURCE_DIR/sw/common/tables.h and SOURCE_DIR/rtl/eslam_pkg.sv
// `make gen` calls it; tests/gen/test_tables_fresh.cpp checks the checked-in files are current.
#include <exception>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "gen/emit.h"

namespace {

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path + ": does the folder exist?");
  out << text;
  if (!out) throw std::runtime_error("write failed: " + path);
  std::cout << "wrote " << path << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc != 2 || std::string(argv[1]) == "--help") {
      std::cerr << "usage: eslam-gen SOURCE_DIR\n"
                   "  writes SOURCE_DIR/" << eslam::gen::kCppTablesPath << " and SOURCE_DIR/"
                << eslam::gen::kSvPackagePath << "\n";
      return argc == 2 ? 0 : 2;
    }
    const std::string root = argv[1];
    const eslam::gen::Tables t = eslam::gen::generate_tables();
    write_file(root + "/" + eslam::gen::kCppTablesPath, eslam::gen::emit_cpp(t));
    write_file(root + "/" + eslam::gen::kSvPackagePath, eslam::gen::emit_sv(t));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "eslam-gen: " << e.what() << "\n";
    return 1;
  }
}
