// OctoMaps in scene YAML (octomap_msgs/OctomapWithPose as robowflex writes it), PCD point
// clouds and .bt files.

// octomap's headers print a line per tree written unless NDEBUG or this is defined.
#define OCTOMAP_NODEBUGOUT

#include "msg_yaml.h"

#include <mbm/error.h>
#include <mbm/limits.h>
#include <mbm/octomap_msg.h>
#include <mbm/paths.h>

#include <octomap/OcTree.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace fs = std::filesystem;

namespace mbm {

namespace {

// ---- zlib and hex, as robowflex's compressHex / decompressHex (boost::iostreams' zlib filter
// with its default parameters: level Z_DEFAULT_COMPRESSION, 15 window bits, memory level 8,
// zlib header; boost::algorithm::hex, which writes upper case) -------------------------------

std::string compress(const std::string& bytes) {
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::string out(size, '\0');
  const int rc = compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                           reinterpret_cast<const Bytef*>(bytes.data()),
                           static_cast<uLong>(bytes.size()), Z_DEFAULT_COMPRESSION);
  MBM_ASSERT(rc == Z_OK);  // the buffer is compressBound bytes: only memory could fail
  out.resize(size);
  return out;
}

std::string toHex(const std::string& bytes) {
  static constexpr char digits[] = "0123456789ABCDEF";
  std::string hex;
  hex.reserve(2 * bytes.size());
  for (const char c : bytes) {
    const auto b = static_cast<unsigned char>(c);
    hex += digits[b >> 4];
    hex += digits[b & 15];
  }
  return hex;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Hex digits to bytes; white space (a folded scalar) is skipped.
std::string fromHex(const std::string& hex, const Yaml& node) {
  std::string bytes;
  bytes.reserve(hex.size() / 2);
  int high = -1;
  for (std::size_t i = 0; i < hex.size(); ++i) {
    const char c = hex[i];
    if (c == ' ' || c == '\n' || c == '\t' || c == '\r') continue;
    const int v = hexValue(c);
    if (v < 0)
      node.fail("expected hex digits (the zlib-compressed tree), got '" + std::string(1, c) +
                "' at character " + std::to_string(i + 1));
    if (high < 0) {
      high = v;
    } else {
      bytes += static_cast<char>(high << 4 | v);
      high = -1;
    }
  }
  if (high >= 0) node.fail("expected hex digits in pairs, got an odd number of them");
  return bytes;
}

std::string inflateData(const std::string& bytes, const Yaml& node) {
  // The zlib header (RFC 1950): deflate, and a check that makes it a multiple of 31.
  const auto b0 = bytes.empty() ? 0u : static_cast<unsigned char>(bytes[0]) + 0u;
  const auto b1 = bytes.size() < 2 ? 0u : static_cast<unsigned char>(bytes[1]) + 0u;
  if (bytes.size() < 2 || (b0 & 15u) != 8 || (b0 << 8 | b1) % 31 != 0)
    node.fail("expected the hex of a zlib-compressed tree, but it has no zlib header");
  z_stream z{};
  const int init = inflateInit(&z);
  MBM_ASSERT(init == Z_OK);  // only memory could fail
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  int rc = Z_OK;
  // There is always room for output, so Z_BUF_ERROR means the input ran out first.
  while (rc == Z_OK) {
    const std::size_t have = out.size();
    if (have > limits::kMaxOctomapBytes) {
      inflateEnd(&z);
      node.fail("the tree inflates to more than " + std::to_string(limits::kMaxOctomapBytes) +
                " bytes: expected at most that (MBM_MAX_OCTOMAP_BYTES)");
    }
    out.resize(have + std::max({have, 4 * bytes.size(), std::size_t{1} << 16}));
    z.next_out = reinterpret_cast<Bytef*>(out.data() + have);
    z.avail_out = static_cast<uInt>(out.size() - have);
    rc = inflate(&z, Z_NO_FLUSH);
    out.resize(out.size() - z.avail_out);
  }
  const std::string why = z.msg ? z.msg : "";
  const std::size_t left = z.avail_in;
  inflateEnd(&z);
  if (rc == Z_BUF_ERROR)
    node.fail("the zlib-compressed tree is cut short (the stream does not end)");
  if (rc != Z_STREAM_END)
    node.fail("expected the hex of a zlib-compressed tree, but it does not decompress" +
              (why.empty() ? std::string() : " (zlib: " + why + ")"));
  if (left > 0)
    node.fail(std::to_string(left) + " bytes after the end of the zlib-compressed tree");
  return out;
}

// The list form: one int8 (or uint8) number per byte of the uncompressed stream.
std::string fromList(const Yaml& node) {
  std::string bytes;
  const YAML::Node& list = node.node();
  bytes.reserve(list.size());
  std::size_t i = 0;
  for (const auto& item : list) {
    int v = 0;
    bool ok = item.IsScalar();
    if (ok) {
      const std::string& s = item.Scalar();
      const char* begin = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
      const auto res = std::from_chars(begin, s.data() + s.size(), v);
      ok = res.ec == std::errc() && res.ptr == s.data() + s.size() && v >= -128 && v <= 255;
    }
    if (!ok) node[i].failExpected("a byte (an integer from -128 to 255)");
    bytes += static_cast<char>(static_cast<unsigned char>(v & 0xff));
    ++i;
  }
  return bytes;
}

// ---- checking a stream before octomap reads it (octomap's readers trust their input: a
// stream cut short or too deep reads memory it never wrote) --------------------------------

constexpr int kTreeDepth = 16;  // octomap::OcTree's fixed depth

class StreamCheck {
 public:
  StreamCheck(const std::string& bytes, const Yaml& node) : bytes_(bytes), node_(node) {}

  // OcTree::readBinaryData: per inner node two bytes of 2-bit child codes (children 0-3, then
  // 4-7; bit pair 2i, 2i+1: 00 unknown, 10 free leaf, 01 occupied leaf, 11 inner), then the
  // inner children in order.
  void binaryNode(int depth) {
    if (pos_ + 2 > bytes_.size())
      fail("the tree ends inside a node at depth " + std::to_string(depth));
    const auto a = static_cast<unsigned char>(bytes_[pos_]);
    const auto b = static_cast<unsigned char>(bytes_[pos_ + 1]);
    pos_ += 2;
    if (depth > 0 && a == 0 && b == 0)
      fail("an inner node at depth " + std::to_string(depth) + " has no children");
    bool inner[8];
    for (int i = 0; i < 8; ++i) {
      const unsigned code = ((i < 4 ? a : b) >> (2 * (i % 4))) & 3u;
      inner[i] = code == 3;
      if (inner[i] && depth + 1 >= kTreeDepth)
        fail("a node at depth " + std::to_string(kTreeDepth) +
             " has children (an OcTree has 16 levels)");
    }
    countNodes(8);
    for (int i = 0; i < 8; ++i)
      if (inner[i]) binaryNode(depth + 1);
  }

  // OcTree::readData: per node its log-odds (float), one byte of child flags, then the
  // children in order.
  void fullNode(int depth) {
    if (pos_ + 5 > bytes_.size())
      fail("the tree ends inside a node at depth " + std::to_string(depth));
    float value = 0;
    std::memcpy(&value, bytes_.data() + pos_, sizeof value);
    if (!std::isfinite(value))
      fail("a node at depth " + std::to_string(depth) + " has log-odds that are not a number");
    const auto children = static_cast<unsigned char>(bytes_[pos_ + 4]);
    pos_ += 5;
    countNodes(1);
    if (children != 0 && depth >= kTreeDepth)
      fail("a node at depth " + std::to_string(kTreeDepth) +
           " has children (an OcTree has 16 levels)");
    for (int i = 0; i < 8; ++i)
      if (children >> i & 1u) fullNode(depth + 1);
  }

  void end() const {
    if (pos_ != bytes_.size())
      fail(std::to_string(bytes_.size() - pos_) + " bytes after the end of the tree");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    node_.fail("not an OcTree stream: " + what);
  }
  // octomap allocates every node the stream describes (a binary inner node: up to 8 children).
  void countNodes(std::uint64_t n) {
    nodes_ += n;
    if (nodes_ > limits::kMaxOctomapNodes)
      node_.fail("more than " + std::to_string(limits::kMaxOctomapNodes) +
                 " nodes in the tree: expected at most that (MBM_MAX_OCTOMAP_NODES)");
  }
  std::uint64_t nodes_ = 0;
  const std::string& bytes_;
  const Yaml& node_;
  std::size_t pos_ = 0;
};

std::string treeStream(const octomap::OcTree& tree, bool binary) {
  std::ostringstream out(std::ios::binary);
  if (binary) tree.writeBinaryData(out);
  else tree.writeData(out);
  MBM_ASSERT(out.good());
  return std::move(out).str();
}

// ---- PCD -------------------------------------------------------------------------------

void appendFloatLE(std::string& out, float v) {
  const auto u = std::bit_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) out += static_cast<char>(u >> (8 * i) & 0xffu);
}

float readFloatLE(const char* p) {
  std::uint32_t u = 0;
  for (int i = 0; i < 4; ++i) u |= std::uint32_t{static_cast<unsigned char>(p[i])} << (8 * i);
  return std::bit_cast<float>(u);
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

std::string encodeOctomapData(const octomap::OcTree& tree, bool binary) {
  return toHex(compress(treeStream(tree, binary)));
}

std::shared_ptr<octomap::OcTree> decodeOctomapData(const Yaml& data, double resolution,
                                                   bool binary) {
  if (!(std::isfinite(resolution) && resolution > 0))
    data.fail("the octomap resolution must be a positive number of metres, got " +
              msg::formatDouble(resolution));
  std::string bytes;
  if (data.isSequence()) {
    bytes = fromList(data);
  } else if (data.isScalar()) {
    const std::string& hex = data.node().Scalar();
    if (!hex.empty()) bytes = inflateData(fromHex(hex, data), data);
  } else if (data.defined()) {
    data.fail("expected the hex of the zlib-compressed tree or a list of bytes, got a map");
  }
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  if (bytes.empty()) return tree;  // an empty map: octomap's readers would invent a root
  StreamCheck check(bytes, data);
  if (binary) check.binaryNode(0);
  else check.fullNode(0);
  check.end();
  std::istringstream in(bytes, std::ios::binary);
  if (binary) tree->readBinaryData(in);
  else tree->readData(in);
  return tree;
}

void writeOctomapBt(const octomap::OcTree& tree, const fs::path& file) {
  // The header OcTree::writeBinaryConst writes (that one, compiled into liboctomap, prints
  // " done." on stderr), but the resolution in full: octomap's reader takes any digits.
  std::ostringstream out(std::ios::binary);
  out << "# Octomap OcTree binary file\n"
         "# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id " << tree.getTreeType() << "\nsize " << tree.size()
      << "\nres " << msg::formatDouble(tree.getResolution()) << "\ndata\n";
  tree.writeBinaryData(out);
  MBM_ASSERT(out.good());
  writeFileAtomic(file, std::move(out).str());
}

void writePcd(const std::vector<Eigen::Vector3f>& points, const fs::path& file) {
  const std::string n = std::to_string(points.size());
  std::string out =
      "# .PCD v0.7 - Point Cloud Data file format\n"
      "VERSION 0.7\n"
      "FIELDS x y z\n"
      "SIZE 4 4 4\n"
      "TYPE F F F\n"
      "COUNT 1 1 1\n"
      "WIDTH " + n + "\n"
      "HEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\n"
      "POINTS " + n + "\n"
      "DATA binary\n";
  out.reserve(out.size() + 12 * points.size());
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) appendFloatLE(out, p[k]);
  writeFileAtomic(file, out);
}

std::vector<Eigen::Vector3f> readPcd(const fs::path& file) {
  const std::string text = readTextFile(file);
  const std::string name = file.string();
  auto fail = [&](const std::string& what) -> void { throw InputError(name, "", what); };

  // The header: KEY values lines up to DATA.
  std::vector<std::string> fields, sizes, types, counts;
  long long width = -1, height = 1, declared = -1;
  std::string data;
  std::size_t pos = 0;
  while (data.empty()) {
    if (pos >= text.size()) fail("not a PCD file: no DATA line");
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const auto w = words(text.substr(pos, eol - pos));
    pos = eol + 1;
    if (w.empty() || w[0][0] == '#') continue;
    const std::vector<std::string> rest(w.begin() + 1, w.end());
    auto number = [&](const std::string& key) {
      long long v = -1;
      if (rest.size() == 1) {
        const auto res = std::from_chars(rest[0].data(), rest[0].data() + rest[0].size(), v);
        if (res.ec != std::errc() || res.ptr != rest[0].data() + rest[0].size()) v = -1;
      }
      if (v < 0) fail(key + ": expected a count, got '" + (rest.empty() ? "" : rest[0]) + "'");
      return v;
    };
    if (w[0] == "VERSION" || w[0] == "VIEWPOINT") continue;
    if (w[0] == "FIELDS") fields = rest;
    else if (w[0] == "SIZE") sizes = rest;
    else if (w[0] == "TYPE") types = rest;
    else if (w[0] == "COUNT") counts = rest;
    else if (w[0] == "WIDTH") width = number("WIDTH");
    else if (w[0] == "HEIGHT") height = number("HEIGHT");
    else if (w[0] == "POINTS") declared = number("POINTS");
    else if (w[0] == "DATA") data = rest.empty() ? "?" : rest[0];
    else fail("not a PCD file: unknown header line '" + w[0] + "'");
  }
  if (counts.empty()) counts.assign(fields.size(), "1");
  if (fields.empty() || sizes.size() != fields.size() || types.size() != fields.size() ||
      counts.size() != fields.size())
    fail("FIELDS, SIZE, TYPE and COUNT must name the same number of fields");
  if (width < 0) fail("WIDTH: missing");
  if (data != "binary" && data != "ascii") fail("DATA " + data + ": only ascii and binary are read");
  // The data after the header bounds every count (a point takes at least one byte per value),
  // so nothing below is sized by a header's word alone, and WIDTH x HEIGHT cannot overflow.
  const std::size_t available = text.size() - std::min(pos, text.size());
  auto holds = [&](long long count, const char* key, std::size_t bound) {
    if (static_cast<unsigned long long>(count) > bound)
      fail(std::string(key) + " " + std::to_string(count) + ": more points than the file's " +
           std::to_string(available) + " bytes of data can hold");
  };
  holds(width, "WIDTH", available + 1);  // (+1: a HEIGHT of 1 with no points)
  holds(height, "HEIGHT", available + 1);
  const long long n = width * height;
  holds(n, "WIDTH x HEIGHT", available);
  if (declared >= 0 && declared != n)
    fail("POINTS " + std::to_string(declared) + " is not WIDTH x HEIGHT (" + std::to_string(n) + ")");

  // Where x, y, z are among the values of a point (in values and in bytes).
  int xyz_value[3] = {-1, -1, -1};
  std::size_t xyz_byte[3] = {0, 0, 0}, values = 0, stride = 0;
  auto whole = [](const std::string& word, int& v) {
    const auto res = std::from_chars(word.data(), word.data() + word.size(), v);
    return res.ec == std::errc() && res.ptr == word.data() + word.size();
  };
  for (std::size_t f = 0; f < fields.size(); ++f) {
    int size = 0, count = 0;
    if (!whole(sizes[f], size) || (size != 1 && size != 2 && size != 4 && size != 8))
      fail("field " + fields[f] + ": SIZE: expected 1, 2, 4 or 8 bytes, got '" + sizes[f] + "'");
    if (!whole(counts[f], count) || count <= 0 || static_cast<std::size_t>(count) > available + 1)
      fail("field " + fields[f] + ": COUNT: expected a count of values the file can hold, got '" +
           counts[f] + "'");
    for (int k = 0; k < 3; ++k)
      if (fields[f] == std::string(1, static_cast<char>('x' + k))) {
        if (types[f] != "F" || size != 4 || count != 1)
          fail("field " + fields[f] + ": expected TYPE F, SIZE 4, COUNT 1");
        xyz_value[k] = static_cast<int>(values);
        xyz_byte[k] = stride;
      }
    values += static_cast<std::size_t>(count);
    stride += static_cast<std::size_t>(size) * static_cast<std::size_t>(count);
  }
  if (n > 0 && values > available)
    fail("FIELDS: " + std::to_string(values) + " values per point, more than the file's " +
         std::to_string(available) + " bytes of data can hold");
  for (int k = 0; k < 3; ++k)
    if (xyz_value[k] < 0) fail("no field " + std::string(1, static_cast<char>('x' + k)));

  std::vector<Eigen::Vector3f> points;
  if (data == "binary") {
    const std::size_t need = static_cast<std::size_t>(n) * stride;  // both bounded by the file
    if (available < need)
      fail("DATA binary: expected " + std::to_string(need) + " bytes of points, got " +
           std::to_string(available));
    points.reserve(static_cast<std::size_t>(n));
    for (long long i = 0; i < n; ++i) {
      const char* p = text.data() + pos + static_cast<std::size_t>(i) * stride;
      points.emplace_back(readFloatLE(p + xyz_byte[0]), readFloatLE(p + xyz_byte[1]),
                          readFloatLE(p + xyz_byte[2]));
    }
  } else if (data == "ascii") {
    std::istringstream in(text.substr(std::min(pos, text.size())));
    std::vector<std::string> row(values);
    // A point takes at least two characters per value ("0 "): reserve no more than fit.
    points.reserve(std::min(static_cast<std::size_t>(n), available / (2 * values - 1) + 1));
    for (long long i = 0; i < n; ++i) {
      for (auto& v : row)
        if (!(in >> v)) fail("DATA ascii: expected " + std::to_string(n) + " points, the file ends early");
      Eigen::Vector3f p;
      for (int k = 0; k < 3; ++k) {
        const std::string& s = row[static_cast<std::size_t>(xyz_value[k])];
        std::size_t used = 0;
        try {
          p[k] = std::stof(s, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        // "nan" marks a missing point in organised clouds; std::stof reads it.
        if (used != s.size()) fail("DATA ascii: point " + std::to_string(i) + ": not a number '" + s + "'");
      }
      points.push_back(p);
    }
  } else {
    fail("DATA " + data + ": only ascii and binary are read");
  }
  return points;
}

// ---- YAML ---------------------------------------------------------------------------------

namespace msg {

std::optional<OctomapWithPose> readOctomapWithPose(const Yaml& node) {
  if (!node.isMap()) node.failExpected("an octomap {header, origin, octomap}");
  node.warnUnknownKeys({"header", "origin", "octomap"});
  OctomapWithPose map;
  map.frame_id = readFrameId(node);
  if (const Yaml origin = node["origin"]; origin.defined()) map.origin = readPose(origin);
  const Yaml om = node.required("octomap", "an octomap {binary, id, resolution, data}");
  if (!om.isMap()) om.failExpected("an octomap {binary, id, resolution, data}");
  om.warnUnknownKeys({"header", "binary", "id", "resolution", "data"});
  map.map_frame_id = readFrameId(om);
  map.binary = om["binary"].asBool(false);  // the message's default
  const Yaml id = om["id"];
  map.id = id.asString("OcTree");
  const Yaml res = om["resolution"];
  map.resolution = res.asDouble(0.0);
  // A message dump of a scene without a map has the octomap field all the same, with no
  // data (and id '', resolution 0): no map, as MoveIt and robowflex take it.
  const Yaml data = om["data"];
  if (!data.defined() || (data.isSequence() && data.size() == 0) ||
      (data.isScalar() && data.node().Scalar().empty()))
    return std::nullopt;
  if (map.id != "OcTree")
    id.fail("expected OcTree (the tree class MoveIt reads), got '" + map.id + "'");
  if (!(std::isfinite(map.resolution) && map.resolution > 0))
    res.fail("expected a positive number of metres, got " + formatDouble(map.resolution));
  if (map.resolution < limits::kMinOctomapResolution || map.resolution > limits::kMaxOctomapResolution)
    res.fail("expected a cell of " + formatDouble(limits::kMinOctomapResolution) + " to " +
             formatDouble(limits::kMaxOctomapResolution) + " m (MBM_MIN_OCTOMAP_RESOLUTION), got " +
             formatDouble(map.resolution));
  auto tree = decodeOctomapData(data, map.resolution, map.binary);
  if (tree->size() == 0) return std::nullopt;
  map.tree = std::move(tree);
  return map;
}

void emitOctomapWithPose(YAML::Emitter& out, const OctomapWithPose& map) {
  MBM_ASSERT(map.tree != nullptr);
  out << YAML::BeginMap;
  emitHeader(out, map.frame_id);
  out << YAML::Key << "origin" << YAML::Value;
  emitPose(out, map.origin);
  out << YAML::Key << "octomap" << YAML::Value << YAML::BeginMap;
  emitHeader(out, map.map_frame_id);
  out << YAML::Key << "binary" << YAML::Value << map.binary;
  out << YAML::Key << "id" << YAML::Value << map.tree->getTreeType();
  out << YAML::Key << "resolution" << YAML::Value;
  emitDouble(out, map.tree->getResolution());
  out << YAML::Key << "data" << YAML::Value << encodeOctomapData(*map.tree, map.binary);
  out << YAML::EndMap << YAML::EndMap;
}

}  // namespace msg

}  // namespace mbm
