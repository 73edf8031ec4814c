#include "core/stability/bullet_step_profile.h"

#include <LinearMath/btQuickprof.h>

#include <ctime>
#include <stdexcept>

namespace voussoir {
namespace {

// Zones by the address of their name (BT_PROFILE passes string literals).
struct ProfileZone {
  const char* name;
  double seconds = 0;
};
struct ProfileState {
  bool active = false;
  std::vector<ProfileZone> zones;
  std::vector<std::pair<size_t, double>> open;  // zone index, CPU time at entry
  btEnterProfileZoneFunc* previous_enter = nullptr;
  btLeaveProfileZoneFunc* previous_leave = nullptr;
};
ProfileState& profile_state() {
  static ProfileState state;
  return state;
}

// Thread CPU time: other processes on a shared machine do not inflate it.
double thread_cpu_seconds() {
  timespec now;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void enter_profile_zone(const char* name) {
  ProfileState& state = profile_state();
  size_t index = 0;
  while (index < state.zones.size() && state.zones[index].name != name) ++index;
  if (index == state.zones.size()) state.zones.push_back({name});
  state.open.emplace_back(index, thread_cpu_seconds());
}

void leave_profile_zone() {
  ProfileState& state = profile_state();
  if (state.open.empty()) return;  // a zone entered before the hooks were installed
  state.zones[state.open.back().first].seconds += thread_cpu_seconds() - state.open.back().second;
  state.open.pop_back();
}

}  // namespace

BulletStepProfile::BulletStepProfile() {
  ProfileState& state = profile_state();
  if (state.active) throw std::logic_error("BulletStepProfile: one recorder at a time");
  state = ProfileState{};
  state.active = true;
  state.previous_enter = btGetCurrentEnterProfileZoneFunc();
  state.previous_leave = btGetCurrentLeaveProfileZoneFunc();
  btSetCustomEnterProfileZoneFunc(enter_profile_zone);
  btSetCustomLeaveProfileZoneFunc(leave_profile_zone);
}

BulletStepProfile::~BulletStepProfile() {
  ProfileState& state = profile_state();
  btSetCustomEnterProfileZoneFunc(state.previous_enter);
  btSetCustomLeaveProfileZoneFunc(state.previous_leave);
  state.active = false;
}

std::vector<std::pair<std::string, double>> BulletStepProfile::zones() const {
  std::vector<std::pair<std::string, double>> result;
  for (const ProfileZone& zone : profile_state().zones) result.emplace_back(zone.name, zone.seconds);
  return result;
}

}  // namespace voussoir
