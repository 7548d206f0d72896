// Bed checkpoints: a versioned binary file, written atomically, and the
// on-disk cache keyed by bed_key().
#include "snow_bed.h"

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace snowdem::solver {

namespace {

constexpr char kMagic[8] = {'S', 'N', 'O', 'W', 'B', 'E', 'D', '\0'};

class Writer {
public:
    explicit Writer(const std::string& path) : out_(path, std::ios::binary | std::ios::trunc) {
        if (!out_) throw std::runtime_error("cannot write bed checkpoint " + path);
    }
    template <class T>
    void value(const T& v) { out_.write(reinterpret_cast<const char*>(&v), sizeof v); }
    template <class T>
    void array(const std::vector<T>& v) {
        value<std::uint64_t>(v.size());
        out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
    }
    void text(const std::string& s) {
        value<std::uint64_t>(s.size());
        out_.write(s.data(), static_cast<std::streamsize>(s.size()));
    }
    void close() {
        out_.close();
        if (!out_) throw std::runtime_error("writing bed checkpoint failed (disk full?)");
    }

private:
    std::ofstream out_;
};

class Reader {
public:
    explicit Reader(const std::string& path) : in_(path, std::ios::binary), path_(path) {
        if (!in_) throw std::runtime_error("cannot read bed checkpoint " + path);
        in_.seekg(0, std::ios::end);
        size_ = static_cast<std::uint64_t>(in_.tellg());
        in_.seekg(0);
    }
    template <class T>
    T value() {
        T v;
        read(&v, sizeof v);
        return v;
    }
    template <class T>
    std::vector<T> array(std::uint64_t expected) {
        const auto n = value<std::uint64_t>();
        if (n != expected) fail("array length " + std::to_string(n) + ", expected " + std::to_string(expected));
        std::vector<T> v(n);
        read(v.data(), n * sizeof(T));
        return v;
    }
    std::string text() {
        const auto n = value<std::uint64_t>();
        if (n > 4096) fail("string too long");
        std::string s(n, '\0');
        read(s.data(), n);
        return s;
    }
    [[noreturn]] void fail(const std::string& why) {
        throw std::runtime_error("bad bed checkpoint " + path_ + ": " + why);
    }

private:
    void read(void* dst, std::uint64_t bytes) {
        if (bytes > size_) fail("truncated");
        in_.read(static_cast<char*>(dst), static_cast<std::streamsize>(bytes));
        if (!in_) fail("truncated");
    }
    std::ifstream in_;
    std::string path_;
    std::uint64_t size_ = 0;
};

// BedParams as the file has always held it (the struct's bytes), but with
// its padding zero: four bytes after `layers` hold whatever the memory held,
// and the same bed must be the same file byte for byte. Each member is
// copied to its offset in a zeroed buffer.
std::array<char, sizeof(BedParams)> padding_zeroed(const BedParams& b) {
    static_assert(sizeof(BedParams) == 7 * 8, "a BedParams member was added: copy it here too");
    std::array<char, sizeof(BedParams)> bytes{};
    const auto put = [&](const auto& member) {
        const auto offset = reinterpret_cast<const char*>(&member) - reinterpret_cast<const char*>(&b);
        std::memcpy(bytes.data() + offset, &member, sizeof member);
    };
    put(b.slope_angle_rad), put(b.length_m), put(b.width_m), put(b.layers), put(b.seed);
    put(b.settle_max_time_s), put(b.settle_kinetic_energy_J);
    return bytes;
}

// SnowParams is written as it is: doubles only, no padding.
static_assert(sizeof(SnowParams) == 15 * sizeof(double), "SnowParams gained a member: zero its padding as BedParams'");
// A bond is plain data with its padding named and zeroed.
static_assert(sizeof(BondState) == 2 * 4 + 8 * 8 + 2 * 4, "BondState gained a member or padding");

}  // namespace

void save_bed(const SnowBed& bed, const std::string& path) {
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    {
        Writer w(tmp);
        w.value(kMagic);
        w.value(kBedFormatVersion);
        w.text(bed.key);
        w.value(bed.snow);
        w.value(padding_zeroed(bed.bed));
        w.value(bed.seed);
        w.value(bed.surface_height_m);
        w.value(bed.settle_time_s);
        const Particles& p = bed.particles;
        w.value<std::uint64_t>(p.size());
        w.array(p.position_m);
        w.array(p.velocity_m_s);
        w.array(p.angular_velocity_rad_s);
        w.array(p.radius_m);
        w.array(p.mass_kg);
        // held in float, stored in double: the format and the cached beds stay as they were
        w.array(std::vector<double>(p.settled_position_m.begin(), p.settled_position_m.end()));
        w.array(p.flag);
        w.array(p.id);
        w.value<std::uint64_t>(bed.contacts.size());
        w.array(bed.contacts);
        w.value<std::uint64_t>(bed.bonds.size());
        w.array(bed.bonds);
        w.close();
    }
    std::filesystem::rename(tmp, path);
}

SnowBed load_bed(const std::string& path) {
    Reader r(path);
    const auto magic = r.value<std::array<char, 8>>();
    if (std::memcmp(magic.data(), kMagic, 8) != 0) r.fail("not a snowdem bed");
    const auto version = r.value<std::uint32_t>();
    if (version != kBedFormatVersion)
        r.fail("format version " + std::to_string(version) + ", this build reads " + std::to_string(kBedFormatVersion));
    SnowBed bed;
    bed.key = r.text();
    bed.snow = r.value<SnowParams>();
    bed.bed = r.value<BedParams>();
    bed.seed = r.value<std::uint64_t>();
    bed.surface_height_m = r.value<double>();
    bed.settle_time_s = r.value<double>();
    const auto n = r.value<std::uint64_t>();
    Particles& p = bed.particles;
    p.position_m = r.array<double>(3 * n);
    p.velocity_m_s = r.array<double>(3 * n);
    p.angular_velocity_rad_s = r.array<double>(3 * n);
    p.radius_m = r.array<double>(n);
    p.mass_kg = r.array<double>(n);
    const std::vector<double> settled = r.array<double>(3 * n);
    p.settled_position_m.assign(settled.begin(), settled.end());
    p.flag = r.array<std::uint8_t>(n);
    p.id = r.array<std::uint32_t>(n);
    p.force_N.assign(3 * n, 0.0);
    p.torque_Nm.assign(3 * n, 0.0);
    const auto m = r.value<std::uint64_t>();
    bed.contacts = r.array<ContactRecord>(m);
    for (const auto& c : bed.contacts)
        if (c.i >= n || c.j >= n || c.i >= c.j) r.fail("contact out of range");
    const auto bonds = r.value<std::uint64_t>();
    bed.bonds = r.array<BondState>(bonds);
    for (const auto& b : bed.bonds)
        if (b.i >= n || b.j >= n || b.i >= b.j || b.broken > 1) r.fail("bond out of range");
    if (bed.key != bed_key(bed.snow, bed.bed, bed.seed)) r.fail("key does not match its parameters");
    return bed;
}

BedCache::BedCache(std::string directory) : directory_(std::move(directory)) {}

std::string BedCache::path_for(const std::string& key) const { return directory_ + "/bed-" + key + ".bin"; }

SnowBed BedCache::get(const SnowParams& snow, const BedParams& bed, std::uint64_t seed, const Observer& observer) const {
    const std::string key = bed_key(snow, bed, seed);
    const std::string path = path_for(key);
    if (std::filesystem::exists(path)) {
        try {
            return load_bed(path);
        } catch (const std::exception&) {
            // a damaged or foreign file: build it again below
        }
    }
    SnowBed built = build_bed(snow, bed, seed, observer);
    std::filesystem::create_directories(directory_);
    save_bed(built, path);
    return built;
}

}  // namespace snowdem::solver
