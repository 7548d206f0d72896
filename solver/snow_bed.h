#pragma once
// A settled snow bed: built by deposition and settling, kept
// as a checkpoint so every board of a study starts from the identical bed.
#include "bonds/bond_law.h"
#include "neighbor_list.h"
#include "observer.h"
#include "particles.h"
#include "scenario.h"

#include <cstdint>
#include <string>
#include <vector>

namespace snowdem::solver {

/// Version of the checkpoint format; part of every bed key.
inline constexpr std::uint32_t kBedFormatVersion = 2;

/// Blocks of the settling's force pass (DemConfig::force_blocks), whatever
/// the thread count: a bed key then names one bed, bit for bit, on every
/// machine (one thread takes both blocks; threads beyond two idle in that
/// pass). Two, so that beds settled on two cores keep their bits and keys.
inline constexpr int kBedForceBlocks = 2;

/// One touching pair and its tangential spring, kept in the checkpoint.
struct ContactRecord {
    std::uint32_t i = 0, j = 0;   ///< particle indices, i < j
    double spring_m[3] = {0, 0, 0};  ///< tangential displacement xi, for the force on i (m)
};

struct SnowBed {
    SnowParams snow;
    BedParams bed;
    std::uint64_t seed = 0;
    Particles particles;          ///< slope frame
    std::vector<ContactRecord> contacts;
    std::vector<BondState> bonds;  ///< bonded snow's bonds (formed settled, sorted by (i, j)); empty: unbonded
    double surface_height_m = 0;  ///< z of the loose-snow surface above the slope plane (m)
    double settle_time_s = 0;     ///< simulated settling time used (s)
    std::string key;              ///< bed_key() of the parameters
};

/// Particles a bed will hold (mobile + fixed base), computed from the lattice
/// the deposition uses; cheap, for limits at the service edge.
struct ParticleCount {
    long mobile = 0, fixed = 0;
};
ParticleCount estimate_particle_count(const SnowParams& snow, const BedParams& bed);

/// The bed's settled springs as a neighbour list, for the first rebuild to
/// hand over (so a run starts with the bed loaded as it settled).
NeighborList neighbor_list_from_contacts(std::size_t particles, const std::vector<ContactRecord>& contacts);

/// Hash of everything a bed depends on (bed, snow, seed, checkpoint format), hex.
std::string bed_key(const SnowParams& snow, const BedParams& bed, std::uint64_t seed);

/// Deposits and settles a bed. Throws NumericalFailure or Cancelled.
SnowBed build_bed(const SnowParams& snow, const BedParams& bed, std::uint64_t seed,
                  const Observer& observer = {});

/// Writes a checkpoint (binary, versioned); atomic (temp file + rename).
void save_bed(const SnowBed& bed, const std::string& path);
/// Reads a checkpoint; throws std::runtime_error on a bad or foreign file.
SnowBed load_bed(const std::string& path);

/// Beds on disk by key: get() loads the checkpoint or builds and saves it.
class BedCache {
public:
    explicit BedCache(std::string directory);
    SnowBed get(const SnowParams& snow, const BedParams& bed, std::uint64_t seed,
                const Observer& observer = {}) const;
    std::string path_for(const std::string& key) const;
    const std::string& directory() const { return directory_; }

private:
    std::string directory_;
};

}  // namespace snowdem::solver
