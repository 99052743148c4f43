/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_gamma/xyz_io.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace pcl_gamma
{

namespace
{

bool
isBlank(char c)
{
  // strtod's white space (C locale) other than the newline, which ends a line.
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/** The number at \a s (no blank before it) of the line ending at \a end, as
 * strtod would read it; false where strtod finds none or overflows.
 * from_chars reads the usual decimal forms several times faster; whatever
 * it does not end on a blank or the line's end (a '+', hexadecimal, a range
 * error), and a NaN (strtod keeps its payload), goes to strtod, so the
 * result is strtod's in every case. */
bool
readNumber(const char*& s, const char* end, double& value)
{
  const std::from_chars_result r = std::from_chars(s, end, value);
  if (r.ec == std::errc() && (r.ptr == end || isBlank(*r.ptr)) && !std::isnan(value)) {
    s = r.ptr;
    return true;
  }
  const std::string rest(s, end); // strtod needs a terminated string
  char* stop = nullptr;
  errno = 0;
  value = std::strtod(rest.c_str(), &stop);
  // ERANGE on underflow still yields the nearest double: keep it.
  if (stop == rest.c_str() || (errno == ERANGE && (value == HUGE_VAL || value == -HUGE_VAL)))
    return false;
  s += stop - rest.c_str();
  return true;
}

/** Appends the points of the whole lines in [text, text + size), counting
 * them on from \a line_no. */
bool
appendLines(const char* text,
            std::size_t size,
            const std::string& name,
            std::size_t& line_no,
            std::vector<double>& xyz,
            std::string* error)
{
  const char* const text_end = text + size;
  for (const char* line = text; line < text_end;) {
    const char* newline =
        static_cast<const char*>(std::memchr(line, '\n', std::size_t(text_end - line)));
    const char* next = newline ? newline + 1 : text_end;
    // A NUL ends the line's text, as it did when lines were C strings.
    const char* nul = static_cast<const char*>(std::memchr(line, '\0', std::size_t(next - line)));
    const char* end = nul ? nul : newline ? newline : text_end;
    ++line_no;
    const char* s = line;
    line = next;
    while (s < end && (*s == ' ' || *s == '\t' || *s == '\r'))
      ++s;
    if (s == end || *s == '#')
      continue;
    double v[3];
    for (double& value : v) {
      while (s < end && isBlank(*s))
        ++s;
      if (s == end || !readNumber(s, end, value)) {
        if (error)
          *error = name + ":" + std::to_string(line_no) + ": expected three numbers";
        xyz.clear();
        return false;
      }
    }
    xyz.insert(xyz.end(), v, v + 3);
  }
  return true;
}

} // namespace

bool
parseXyz(const char* text,
         std::size_t size,
         const std::string& name,
         std::vector<double>& xyz,
         std::string* error)
{
  xyz.clear();
  std::size_t line_no = 0;
  return appendLines(text, size, name, line_no, xyz, error);
}

bool
readXyz(const std::string& path, std::vector<double>& xyz, std::string* error)
{
  xyz.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error)
      *error = "cannot open '" + path + "'";
    return false;
  }
  return readXyz(in, path, xyz, error);
}

bool
readXyz(std::istream& in, const std::string& path, std::vector<double>& xyz, std::string* error)
{
  xyz.clear();
  // Blocks of whole lines: the file is never held whole.
  constexpr std::size_t kBlock = std::size_t(1) << 20;
  std::string buffer;
  std::size_t line_no = 0;
  for (;;) {
    const std::size_t kept = buffer.size();
    buffer.resize(kept + kBlock);
    in.read(&buffer[kept], std::streamsize(kBlock));
    buffer.resize(kept + std::size_t(in.gcount()));
    if (!in) // the end (or an error: what was read is used, as getline did)
      return appendLines(buffer.data(), buffer.size(), path, line_no, xyz, error);
    const std::size_t last = buffer.rfind('\n');
    if (last == std::string::npos)
      continue; // one long line so far
    if (!appendLines(buffer.data(), last + 1, path, line_no, xyz, error))
      return false;
    buffer.erase(0, last + 1);
  }
}

bool
writeXyz(const std::string& path, const std::vector<double>& xyz, std::string* error)
{
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    if (error)
      *error = "cannot write '" + path + "'";
    return false;
  }
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    std::fprintf(f, "%.17g %.17g %.17g\n", xyz[i], xyz[i + 1], xyz[i + 2]);
  const bool ok = std::fclose(f) == 0;
  if (!ok && error)
    *error = "error while writing '" + path + "'";
  return ok;
}

bool
readFaces(const std::string& path,
          std::vector<std::vector<std::uint32_t>>& faces,
          std::string* error,
          std::vector<std::size_t>* lines)
{
  faces.clear();
  if (lines)
    lines->clear();
  std::ifstream in(path);
  if (!in) {
    if (error)
      *error = "cannot open the constraints file '" + path + "'";
    return false;
  }
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    std::istringstream words(line);
    std::vector<std::uint32_t> face;
    for (std::string w; words >> w;) {
      char* end = nullptr;
      errno = 0;
      const unsigned long long v = std::strtoull(w.c_str(), &end, 10);
      if (w[0] < '0' || w[0] > '9' || *end != '\0' || errno == ERANGE || v > 0xfffffffeull) {
        if (error)
          *error = path + ":" + std::to_string(number) + ": '" + w +
                   "' is not a point index (a whole number from 0)";
        return false;
      }
      face.push_back(static_cast<std::uint32_t>(v));
    }
    if (face.empty())
      continue;
    faces.push_back(std::move(face));
    if (lines)
      lines->push_back(number);
  }
  if (in.bad()) {
    if (error)
      *error = "cannot read the constraints file '" + path + "'";
    return false;
  }
  return true;
}

} // namespace pcl_gamma
