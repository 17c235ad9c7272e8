#pragma once

#include <string>

namespace pcl_grasp
{
namespace io
{
/** The object file formats the readers understand. */
enum class FileFormat
{
  pcd,
  ply,
  obj,
  stl,
  off
};

/** Upper-case name of a format ("PLY", "OBJ", ...), for messages. */
const char* formatName(FileFormat format);

/** The format of a file, from its extension (case-insensitive: .pcd .ply .obj .stl .off).
 *
 * Formats with a magic line (PLY "ply", OFF "OFF"/"COFF"/..., PCD header keywords) are confirmed
 * from the first bytes when the file can be read; a mismatch is an InputError naming the file. A
 * file with another or no extension is recognised by those magic lines alone, and is otherwise an
 * InputError "<path>: unknown format (extension '.xyz')". */
FileFormat detectFileFormat(const std::string& path);

/** The format recognised from a file's first bytes by its magic line, if it has one: sets format
 * and returns true for PLY, OFF, PCD and ascii STL ("solid" followed by "facet"). OBJ and binary
 * STL have no magic and are never recognised here. */
bool sniffFileFormat(const std::string& head, FileFormat& format);

}  // namespace io
}  // namespace pcl_grasp
