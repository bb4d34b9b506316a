#include "dcabot/stream/blocks.hpp"

#include <fmt/format.h>

#include "dcabot/common/error.hpp"
#include "dcabot/common/hash.hpp"
#include "stream_binary.hpp"

namespace dcabot::experiment {

namespace {

std::uint64_t le_bytes(const char* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t{static_cast<unsigned char>(p[i])} << (8 * i);
  return v;
}
std::uint64_t le_u64(const char* p) { return le_bytes(p, 8); }
std::uint32_t le_u32(const char* p) { return static_cast<std::uint32_t>(le_bytes(p, 4)); }

std::string block_head(std::uint32_t count, std::uint64_t first_index, std::uint32_t bytes) {
  std::string head;
  binary::put_u32(head, count);
  binary::put_u64(head, first_index);
  binary::put_u32(head, bytes);
  return head;
}

}  // namespace

std::string block_file_header(std::string_view magic, std::uint32_t version,
                              std::string_view text) {
  std::string out(magic);
  binary::put_u32(out, version);
  binary::put_u32(out, static_cast<std::uint32_t>(text.size()));
  out += text;
  binary::put_u64(out, fnv1a64(out));
  return out;
}

BlockWriter::BlockWriter(PartFile& file, std::string_view magic, std::uint32_t version,
                         std::string_view header_text)
    : file_(file) {
  file_.append(block_file_header(magic, version, header_text));
}

void BlockWriter::add(std::string_view record) {
  if (payload_.size() + record.size() > kMaxBlockBytes) end_block();
  payload_ += record;
  if (++count_ == kMaxBlockRecords) end_block();
}

void BlockWriter::end_block() {
  if (count_ == 0) return;
  std::string block = block_head(count_, next_index_, static_cast<std::uint32_t>(payload_.size()));
  block += payload_;
  binary::put_u64(block, fnv1a64(block));
  file_.append(block);
  next_index_ += count_;
  count_ = 0;
  payload_.clear();
}

void BlockWriter::flush() {
  end_block();
  file_.flush();
}

void BlockWriter::finish(std::string_view trailer) {
  end_block();
  std::string block = block_head(0, next_index_, static_cast<std::uint32_t>(trailer.size()));
  block += trailer;
  binary::put_u64(block, fnv1a64(block));
  file_.append(block);
  file_.flush();
}

BlockReader::BlockReader(const std::filesystem::path& file, std::string_view magic,
                         std::uint32_t version, bool partial)
    : name_(file.string()), in_(file, std::ios::binary), partial_(partial) {
  if (!std::filesystem::is_regular_file(file) || !in_) throw InputError(name_ + ": cannot read");
  std::string head(magic.size() + 8, '\0');
  if (!read(head.data(), head.size())) fail(0, "shorter than its file header");
  if (std::string_view(head).substr(0, magic.size()) != magic)
    fail(0, "not a dcabot recording of this kind (bad magic)");
  const std::uint32_t found = le_u32(head.data() + magic.size());
  if (found != version)
    fail(magic.size(),
         fmt::format("format version {}; this dcabot reads version {} (record it again with this "
                     "dcabot)",
                     found, version));
  const std::uint32_t text_bytes = le_u32(head.data() + magic.size() + 4);
  if (text_bytes > kMaxHeaderBytes) fail(magic.size() + 4, "header length out of range");
  header_.resize(text_bytes);
  char sum[8];
  if (!read(header_.data(), header_.size()) || !read(sum, 8))
    fail(head.size(), "shorter than its file header");
  if (fnv1a64(header_, fnv1a64(head)) != le_u64(sum))
    fail(0, "file header checksum mismatch (the file is damaged)");
  offset_ = head.size() + header_.size() + 8;
}

void BlockReader::fail(std::uint64_t offset, const std::string& why) const {
  throw InputError(fmt::format("{}: byte {}: {}", name_, offset, why));
}

bool BlockReader::read(char* out, std::size_t n) {
  in_.read(out, static_cast<std::streamsize>(n));
  if (in_.bad()) fail(offset_, "read error");
  return static_cast<std::size_t>(in_.gcount()) == n;
}

bool BlockReader::cut(std::uint64_t at) {
  if (!partial_)
    fail(at,
         "the recording ends before its end block (an interrupted run: `dcabot replay --partial` "
         "reads what it holds)");
  ended_ = true;
  return false;
}

bool BlockReader::next(Block& block) {
  if (ended_) return false;
  char head[16];
  if (!read(head, sizeof head)) return cut(offset_);
  block.count = le_u32(head);
  block.first_index = le_u64(head + 4);
  const std::uint32_t bytes = le_u32(head + 12);
  block.offset = offset_;
  if (bytes > kMaxBlockBytes || block.count > kMaxBlockRecords)
    fail(offset_, "block size out of range (the file is damaged)");
  block.payload.resize(bytes);
  char sum[8];
  if (!read(block.payload.data(), bytes) || !read(sum, 8)) return cut(offset_);
  if (fnv1a64(block.payload, fnv1a64(std::string_view(head, sizeof head))) != le_u64(sum))
    fail(offset_, "block checksum mismatch (the file is damaged)");
  if (block.first_index != records_)
    fail(offset_,
         fmt::format("block of record {} where record {} was due", block.first_index, records_));
  offset_ += sizeof head + bytes + 8;
  if (block.count == 0) {  // the end block
    trailer_ = std::move(block.payload);
    complete_ = ended_ = true;
    char extra;
    if (read(&extra, 1)) fail(offset_, "bytes after the end block");
    return false;
  }
  records_ += block.count;
  return true;
}

}  // namespace dcabot::experiment
