#include "mdn/io/npy.hpp"

#include <zip.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

int64_t NpyArray::size() const {
  int64_t n = 1;
  for (auto d : shape) n *= d;
  return n;
}

NpyArray NpyArray::from_numbers(std::vector<int64_t> shape, std::vector<double> values) {
  NpyArray a;
  a.shape = std::move(shape);
  a.numbers = std::move(values);
  a.dtype = "<f8";
  return a;
}

NpyArray NpyArray::from_string(const std::string& s) {
  NpyArray a;
  a.strings = {s};
  a.dtype = "<U";
  return a;
}

namespace {

// --- a tiny reader for the header's Python dict literal ---
struct HeaderParser {
  std::string_view s;
  size_t p = 0;
  const std::string& name;
  void ws() {
    while (p < s.size() && (s[p] == ' ' || s[p] == '\t' || s[p] == '\n')) ++p;
  }
  [[noreturn]] void fail(const std::string& what) { throw InputError(name, "bad .npy header: " + what); }
  std::string str() {
    ws();
    if (p >= s.size() || (s[p] != '\'' && s[p] != '"')) fail("expected a quoted string");
    char q = s[p++];
    size_t start = p;
    while (p < s.size() && s[p] != q) ++p;
    if (p >= s.size()) fail("unterminated string");
    return std::string(s.substr(start, p++ - start));
  }
  void expect(char c) {
    ws();
    if (p >= s.size() || s[p] != c) fail(std::string("expected '") + c + "'");
    ++p;
  }
  bool peek(char c) {
    ws();
    return p < s.size() && s[p] == c;
  }
};

struct Header {
  std::string descr;
  bool fortran = false;
  std::vector<int64_t> shape;
};

Header parse_header(std::string_view text, const std::string& name) {
  HeaderParser hp{text, 0, name};
  Header h;
  bool have_descr = false, have_shape = false, have_order = false;
  hp.expect('{');
  while (!hp.peek('}')) {
    std::string key = hp.str();
    hp.expect(':');
    if (key == "descr") {
      if (hp.peek('[')) throw InputError(name, "structured dtypes are not supported (expected f4/f8, integers or strings)");
      h.descr = hp.str();
      have_descr = true;
    } else if (key == "fortran_order") {
      hp.ws();
      if (text.substr(hp.p, 4) == "True") {
        h.fortran = true;
        hp.p += 4;
      } else if (text.substr(hp.p, 5) == "False") {
        hp.p += 5;
      } else {
        hp.fail("fortran_order must be True or False");
      }
      have_order = true;
    } else if (key == "shape") {
      hp.expect('(');
      while (!hp.peek(')')) {
        hp.ws();
        size_t start = hp.p;
        while (hp.p < text.size() && std::isdigit(static_cast<unsigned char>(text[hp.p]))) ++hp.p;
        if (start == hp.p) hp.fail("shape must be a tuple of non-negative integers");
        if (hp.p - start > 15) throw InputError(name, "array dimension is absurdly large");
        h.shape.push_back(std::stoll(std::string(text.substr(start, hp.p - start))));
        if (hp.peek(',')) ++hp.p;
      }
      hp.expect(')');
      have_shape = true;
    } else {
      hp.fail("unknown key '" + key + "'");
    }
    if (hp.peek(',')) ++hp.p;
  }
  if (!have_descr || !have_shape || !have_order) hp.fail("descr, fortran_order and shape are required");
  return h;
}

template <typename T>
T load_le(const unsigned char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

void append_utf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

}  // namespace

NpyArray parse_npy(std::string_view bytes, const std::string& name, const ReadLimits& limits) {
  static const char magic[] = "\x93NUMPY";
  if (bytes.size() < 10 || std::memcmp(bytes.data(), magic, 6) != 0) throw InputError(name, "not a .npy array (bad magic)");
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  const int major = u[6];
  size_t header_len, header_start;
  if (major == 1) {
    header_len = u[8] | (u[9] << 8);
    header_start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw InputError(name, "truncated .npy header");
    header_len = static_cast<size_t>(u[8]) | (static_cast<size_t>(u[9]) << 8) | (static_cast<size_t>(u[10]) << 16) |
                 (static_cast<size_t>(u[11]) << 24);
    header_start = 12;
  } else {
    throw InputError(name, "unsupported .npy version " + std::to_string(major));
  }
  if (header_len > bytes.size() - header_start) throw InputError(name, "truncated .npy header");
  Header h = parse_header(bytes.substr(header_start, header_len), name);
  if (h.fortran) throw InputError(name, "Fortran-order arrays are not supported (save with C order)");
  const std::string& d = h.descr;
  if (d.size() < 3) throw InputError(name, "unsupported dtype '" + d + "'");
  const char order = d[0], kind = d[1];
  if (order != '<' && order != '>' && order != '|' && order != '=')
    throw InputError(name, "unsupported dtype '" + d + "'");
  int itemsize = 0;
  try {
    itemsize = std::stoi(d.substr(2));
  } catch (...) {
    throw InputError(name, "unsupported dtype '" + d + "'");
  }
  const bool swap = order == '>';
  bool ok = (kind == 'f' && (itemsize == 4 || itemsize == 8)) ||
            ((kind == 'i' || kind == 'u') && (itemsize == 1 || itemsize == 2 || itemsize == 4 || itemsize == 8)) ||
            (kind == 'b' && itemsize == 1) || ((kind == 'U' || kind == 'S') && itemsize > 0 && itemsize < (1 << 20));
  if (!ok) throw InputError(name, "unsupported dtype '" + d + "' (expected f4, f8, integers, bool or strings)");
  const size_t elem_bytes = kind == 'U' ? static_cast<size_t>(itemsize) * 4 : static_cast<size_t>(itemsize);
  uint64_t count = 1;
  for (auto dim : h.shape) {
    if (dim < 0 || (dim > 0 && count > limits.max_values / static_cast<uint64_t>(dim)))
      throw InputError(name, "array shape is over the limit of " + std::to_string(limits.max_values) + " values");
    count *= static_cast<uint64_t>(dim);
  }
  const size_t data_start = header_start + header_len;
  const uint64_t need = count * elem_bytes;
  if (bytes.size() - data_start < need)
    throw InputError(name, "array data is truncated: " + std::to_string(bytes.size() - data_start) + " bytes for a shape that needs " +
                               std::to_string(need));
  NpyArray a;
  a.shape = h.shape;
  a.dtype = d;
  const unsigned char* p = u + data_start;
  if (kind == 'U' || kind == 'S') {
    a.strings.resize(count);
    for (uint64_t i = 0; i < count; ++i) {
      std::string s;
      for (int c = 0; c < itemsize; ++c) {
        uint32_t cp = kind == 'U' ? load_le<uint32_t>(p + (i * itemsize + c) * 4, swap) : p[i * itemsize + c];
        if (cp == 0) break;
        append_utf8(s, cp);
      }
      a.strings[i] = s;
    }
    return a;
  }
  a.numbers.resize(count);
  for (uint64_t i = 0; i < count; ++i) {
    const unsigned char* e = p + i * itemsize;
    double v = 0;
    switch (kind) {
      case 'f': v = itemsize == 4 ? load_le<float>(e, swap) : load_le<double>(e, swap); break;
      case 'b': v = e[0] ? 1.0 : 0.0; break;
      case 'i':
        v = itemsize == 1 ? static_cast<double>(static_cast<int8_t>(e[0]))
            : itemsize == 2 ? load_le<int16_t>(e, swap)
            : itemsize == 4 ? load_le<int32_t>(e, swap)
                            : static_cast<double>(load_le<int64_t>(e, swap));
        break;
      default:
        v = itemsize == 1 ? e[0]
            : itemsize == 2 ? load_le<uint16_t>(e, swap)
            : itemsize == 4 ? load_le<uint32_t>(e, swap)
                            : static_cast<double>(load_le<uint64_t>(e, swap));
    }
    a.numbers[i] = v;
  }
  return a;
}

std::string format_npy(const NpyArray& a) {
  std::string descr;
  size_t maxlen = 1;
  std::vector<std::u32string> wide;
  if (a.is_string()) {
    for (const auto& s : a.strings) {
      std::u32string w;
      for (size_t i = 0; i < s.size();) {  // UTF-8 decode
        unsigned char c = static_cast<unsigned char>(s[i]);
        uint32_t cp;
        int n;
        if (c < 0x80) { cp = c; n = 1; }
        else if ((c >> 5) == 6) { cp = c & 0x1F; n = 2; }
        else if ((c >> 4) == 14) { cp = c & 0x0F; n = 3; }
        else { cp = c & 0x07; n = 4; }
        for (int k = 1; k < n && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
        w += static_cast<char32_t>(cp);
        i += n;
      }
      maxlen = std::max(maxlen, w.size());
      wide.push_back(w);
    }
    descr = "<U" + std::to_string(maxlen);
  } else {
    descr = "<f8";
  }
  std::string shape = "(";
  for (size_t i = 0; i < a.shape.size(); ++i) shape += std::to_string(a.shape[i]) + (a.shape.size() == 1 ? "," : i + 1 < a.shape.size() ? ", " : "");
  shape += ")";
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shape + ", }";
  const size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(header.size() & 0xFF);
  out += static_cast<char>((header.size() >> 8) & 0xFF);
  out += header;
  if (a.is_string()) {
    for (const auto& w : wide)
      for (size_t c = 0; c < maxlen; ++c) {
        uint32_t cp = c < w.size() ? static_cast<uint32_t>(w[c]) : 0;
        out.append(reinterpret_cast<const char*>(&cp), 4);
      }
  } else {
    out.append(reinterpret_cast<const char*>(a.numbers.data()), a.numbers.size() * sizeof(double));
  }
  return out;
}

namespace {

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

Npz read_archive(zip_t* za, const std::string& name, const ReadLimits& limits) {
  Npz out;
  const zip_int64_t n = zip_get_num_entries(za, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(za, i, 0, &st) != 0) throw InputError(name, "corrupt zip directory entry " + std::to_string(i));
    std::string member = st.name ? st.name : "";
    if (!member.empty() && member.back() == '/') continue;
    if (!(st.valid & ZIP_STAT_SIZE)) throw InputError(name + ":" + member, "zip member without a size");
    if (st.size > limits.max_member_bytes)
      throw InputError(name + ":" + member, "member declares " + std::to_string(st.size) + " bytes, over the limit of " +
                                                std::to_string(limits.max_member_bytes));
    std::unique_ptr<zip_file_t, ZipFileCloser> f(zip_fopen_index(za, i, 0));
    if (!f) throw InputError(name + ":" + member, std::string("cannot open zip member: ") + zip_strerror(za));
    std::string data(st.size, '\0');
    zip_uint64_t got = 0;
    while (got < st.size) {
      zip_int64_t r = zip_fread(f.get(), data.data() + got, st.size - got);
      if (r < 0) throw InputError(name + ":" + member, std::string("corrupt zip member: ") + zip_file_strerror(f.get()));
      if (r == 0) break;
      got += static_cast<zip_uint64_t>(r);
    }
    if (got != st.size) throw InputError(name + ":" + member, "zip member is truncated");
    char extra;
    if (zip_fread(f.get(), &extra, 1) > 0) throw InputError(name + ":" + member, "zip member inflates past its declared size");
    std::string key = member;
    if (key.size() > 4 && key.compare(key.size() - 4, 4, ".npy") == 0) key.resize(key.size() - 4);
    out[key] = parse_npy(data, name + ":" + member, limits);
  }
  return out;
}

}  // namespace

Npz parse_npz(std::string_view bytes, const std::string& name, const ReadLimits& limits) {
  zip_error_t err;
  zip_error_init(&err);
  zip_source_t* src = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &err);
  if (!src) throw InputError(name, "cannot read the archive");
  zip_t* za = zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &err);
  if (!za) {
    std::string msg = zip_error_strerror(&err);
    zip_source_free(src);
    zip_error_fini(&err);
    throw InputError(name, "not a valid npz (zip) archive: " + msg);
  }
  std::unique_ptr<zip_t, ZipCloser> guard(za);
  return read_archive(za, name, limits);
}

Npz read_npz(const std::string& path, const ReadLimits& limits) {
  const std::string bytes = read_file(path, limits.max_file_bytes);
  return parse_npz(bytes, path, limits);
}

void write_npz(const std::string& path, const Npz& arrays, bool compress) {
  AtomicOutput out(path);
  int errcode = 0;
  zip_t* za = zip_open(out.temp_path().c_str(), ZIP_CREATE | ZIP_TRUNCATE, &errcode);
  if (!za) throw InputError(path, "cannot create the output file");
  std::vector<std::string> buffers;
  buffers.reserve(arrays.size());
  for (const auto& [key, arr] : arrays) {
    buffers.push_back(format_npy(arr));
    zip_source_t* s = zip_source_buffer(za, buffers.back().data(), buffers.back().size(), 0);
    zip_int64_t idx = s ? zip_file_add(za, (key + ".npy").c_str(), s, ZIP_FL_OVERWRITE) : -1;
    if (idx < 0) {
      if (s) zip_source_free(s);
      zip_discard(za);
      throw std::runtime_error(path + ": cannot add member " + key);
    }
    zip_set_file_compression(za, idx, compress ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
  }
  if (zip_close(za) != 0) {
    std::string msg = zip_strerror(za);
    zip_discard(za);
    throw std::runtime_error(path + ": cannot write the archive: " + msg);
  }
  out.commit();
}

}  // namespace mdn
