#include "common/mission/mission.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "common/mission/field_loader.h"
#include "common/mission/vehicle_loader.h"
#include "common/util/json_reader.h"

namespace titan::mission {
namespace {

using util::JsonReader;
using util::UnitKind;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
// Stage I propellant the stage 0 mass-properties table must cover beyond SRM burnout is checked
// to within this [kg] (masses are rounded in the files).
constexpr double kMassRangeSlack = 1.0;

std::string Num(double v) { return util::Json::FormatNumber(v); }

constexpr const char* kEventNames[kEventCount] = {"go_inertial",
                                                  "srm_ignition",
                                                  "roll_start",
                                                  "roll_end",
                                                  "pitch_yaw_start",
                                                  "load_relief_start",
                                                  "max_q",
                                                  "load_relief_end",
                                                  "stage0_staging",
                                                  "stage1_ignition",
                                                  "srm_separation",
                                                  "stage1_guidance_start",
                                                  "fairing_separation",
                                                  "stage1_shutdown",
                                                  "stage12_separation",
                                                  "stage2_guidance_start",
                                                  "stage2_shutdown",
                                                  "upper_stage_separation"};

std::string KnownEvents() {
  std::string out;
  for (const char* n : kEventNames) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

double AngleIn(const JsonReader& r, std::string_view key, double lo, double hi, bool hi_open) {
  const double x = LoadFiniteQuantity(r, key, UnitKind::kAngle);
  if (!(x >= lo && (hi_open ? x < hi : x <= hi))) {
    r.Fail(key, "must be in [" + Num(lo / kDeg) + ", " + Num(hi / kDeg) + (hi_open ? ")" : "]") +
                    " deg, got " + Num(x / kDeg) + " deg");
  }
  return x;
}

EventId LoadEventName(const JsonReader& r, std::string_view key) {
  const std::string name = r.String(key);
  const std::optional<EventId> id = EventFromName(name);
  if (!id) r.Fail(key, "unknown event '" + name + "' (known: " + KnownEvents() + ")");
  return *id;
}

int LoadStageIndex(const JsonReader& r, std::string_view key, const vehicle::Vehicle& v) {
  const std::string name = r.String(key);
  for (int k = 0; k < v.stage_count(); ++k) {
    if (v.stage(k).name == name) return k;
  }
  r.Fail(key, "unknown stage '" + name + "' (known: stage1, stage2)");
}

void LoadArming(const JsonReader& e, EventSpec& spec) {
  if (e.Has("armed_after"))
    spec.armed_after_time = LoadFiniteQuantity(e, "armed_after", UnitKind::kTime);
  if (e.Has("armed_after_event")) {
    const EventId ref = LoadEventName(e, "armed_after_event");
    if (static_cast<int>(ref) >= static_cast<int>(spec.id)) {
      e.Fail("armed_after_event", "must be an event before '" + std::string(EventName(spec.id)) +
                                      "' in the sequence, got '" + EventName(ref) + "'");
    }
    spec.armed_after_event = ref;
  }
}

EventSpec LoadEvent(const JsonReader& e, const vehicle::Vehicle& v) {
  EventSpec spec;
  spec.id = LoadEventName(e, "name");
  const std::string trigger = e.String("trigger");
  const EventTrigger required = RequiredTrigger(spec.id);
  if (trigger != EventTriggerName(required)) {
    e.Fail("trigger", "event '" + std::string(EventName(spec.id)) + "' must be triggered by '" +
                          EventTriggerName(required) + "', got '" + trigger + "'");
  }
  spec.trigger = required;
  switch (required) {
    case EventTrigger::kTime:
      e.RejectUnknownFields({"name", "trigger", "time"});
      spec.time = LoadFiniteQuantity(e, "time", UnitKind::kTime);
      break;
    case EventTrigger::kAfter:
      e.RejectUnknownFields({"name", "trigger", "event", "delay"});
      spec.reference = LoadEventName(e, "event");
      if (static_cast<int>(spec.reference) >= static_cast<int>(spec.id)) {
        e.Fail("event", "must be an event before '" + std::string(EventName(spec.id)) +
                            "' in the sequence, got '" + EventName(spec.reference) + "'");
      }
      spec.delay = LoadNonNegativeQuantity(e, "delay", UnitKind::kTime);
      break;
    case EventTrigger::kMaxDynamicPressure:
      e.RejectUnknownFields({"name", "trigger", "armed_after", "armed_after_event"});
      LoadArming(e, spec);
      break;
    case EventTrigger::kAxialAccelerationBelow:
      e.RejectUnknownFields({"name", "trigger", "threshold_g", "armed_after", "armed_after_event"});
      spec.threshold = e.PositiveNumber("threshold_g") * vehicle::kStandardGravity;
      LoadArming(e, spec);
      break;
    case EventTrigger::kHeatingRateBelow:
      e.RejectUnknownFields(
          {"name", "trigger", "threshold_W_m2", "armed_after", "armed_after_event"});
      spec.threshold = e.PositiveNumber("threshold_W_m2");
      LoadArming(e, spec);
      break;
    case EventTrigger::kPropellantDepletion:
    case EventTrigger::kGuidanceCutoff: {
      e.RejectUnknownFields({"name", "trigger", "stage"});
      spec.stage = LoadStageIndex(e, "stage", v);
      const vehicle::ShutdownMode mode = required == EventTrigger::kPropellantDepletion
                                             ? vehicle::ShutdownMode::kDepletion
                                             : vehicle::ShutdownMode::kGuidanceCutoff;
      if (v.stage(spec.stage).shutdown != mode) {
        e.Fail("stage", "stage '" + v.stage(spec.stage).name + "' shuts down by '" +
                            vehicle::ShutdownModeName(v.stage(spec.stage).shutdown) +
                            "' in the vehicle file, not '" + vehicle::ShutdownModeName(mode) + "'");
      }
      break;
    }
  }
  return spec;
}

std::array<EventSpec, kEventCount> LoadEvents(const JsonReader& root, const vehicle::Vehicle& v) {
  std::array<EventSpec, kEventCount> events{};
  std::array<bool, kEventCount> seen{};
  std::array<std::string, kEventCount> where{};
  for (const JsonReader& e : root.Array("events")) {
    EventSpec spec = LoadEvent(e, v);
    const auto k = static_cast<std::size_t>(spec.id);
    if (seen[k]) {
      e.Fail("name",
             "duplicate event '" + std::string(EventName(spec.id)) + "' (also " + where[k] + ")");
    }
    seen[k] = true;
    where[k] = e.path();
    events[k] = spec;
  }
  for (int k = 0; k < kEventCount; ++k) {
    if (!seen[static_cast<std::size_t>(k)]) {
      root.Fail("events", std::string("missing event '") + kEventNames[k] + "'");
    }
  }
  // Fixed times increase along the sequence; the epoch is SRM ignition.
  const EventSpec& ignition = events[static_cast<std::size_t>(EventId::kSrmIgnition)];
  if (ignition.time != 0.0) {
    JsonReader(root.value(), root.source(), where[static_cast<std::size_t>(EventId::kSrmIgnition)])
        .Fail("time", "srm_ignition defines the epoch and must be at 0 s, got " +
                          Num(ignition.time) + " s");
  }
  int previous = -1;
  for (int k = 0; k < kEventCount; ++k) {
    const EventSpec& s = events[static_cast<std::size_t>(k)];
    if (s.trigger != EventTrigger::kTime) continue;
    if (previous >= 0 && !(s.time > events[static_cast<std::size_t>(previous)].time)) {
      JsonReader(root.value(), root.source(), where[static_cast<std::size_t>(k)])
          .Fail("time", std::string(kEventNames[k]) + " at " + Num(s.time) + " s must come after " +
                            kEventNames[previous] + " at " +
                            Num(events[static_cast<std::size_t>(previous)].time) + " s");
    }
    previous = k;
  }
  return events;
}

Stage0Steering LoadSteering(const JsonReader& st, const std::array<EventSpec, kEventCount>& ev) {
  st.RejectUnknownFields({"roll", "pitch_yaw_segments"});
  Stage0Steering out;
  const JsonReader roll = st.Object("roll");
  roll.RejectUnknownFields({"start_event", "end_event", "rate"});
  const EventId start = LoadEventName(roll, "start_event");
  const EventId end = LoadEventName(roll, "end_event");
  for (const auto& [key, id] : {std::pair{"start_event", start}, std::pair{"end_event", end}}) {
    if (ev[static_cast<std::size_t>(id)].trigger != EventTrigger::kTime) {
      roll.Fail(key, std::string("event '") + EventName(id) + "' must have a fixed time");
    }
  }
  out.roll_start = ev[static_cast<std::size_t>(start)].time;
  out.roll_end = ev[static_cast<std::size_t>(end)].time;
  if (!(out.roll_end > out.roll_start)) {
    roll.Fail("end_event", "must come after start_event");
  }
  out.roll_rate = LoadFiniteQuantity(roll, "rate", UnitKind::kAngularRate);

  const std::vector<JsonReader> segs = st.Array("pitch_yaw_segments");
  if (segs.empty()) st.Fail("pitch_yaw_segments", "at least one segment is required");
  const double first = ev[static_cast<std::size_t>(EventId::kPitchYawStart)].time;
  const double last = ev[static_cast<std::size_t>(EventId::kStage1GuidanceStart)].time;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const JsonReader& s = segs[k];
    s.RejectUnknownFields({"start", "end", "pitch_rate", "pitch_acceleration_deg_s2", "yaw_rate",
                           "yaw_acceleration_deg_s2"});
    SteeringSegment seg;
    seg.start = LoadFiniteQuantity(s, "start", UnitKind::kTime);
    seg.end = LoadFiniteQuantity(s, "end", UnitKind::kTime);
    seg.pitch_rate = LoadFiniteQuantity(s, "pitch_rate", UnitKind::kAngularRate);
    seg.yaw_rate = LoadFiniteQuantity(s, "yaw_rate", UnitKind::kAngularRate);
    seg.pitch_acceleration = s.Number("pitch_acceleration_deg_s2") * kDeg;
    seg.yaw_acceleration = s.Number("yaw_acceleration_deg_s2") * kDeg;
    if (!(seg.end > seg.start)) {
      s.Fail("end", Num(seg.end) + " s must be after start " + Num(seg.start) + " s");
    }
    const double expected_start = k == 0 ? first : out.segments.back().end;
    if (seg.start != expected_start) {
      s.Fail("start", Num(seg.start) + " s must be " + Num(expected_start) + " s (" +
                          (k == 0 ? "the pitch_yaw_start event" : "the previous segment's end") +
                          "; segments are contiguous)");
    }
    out.segments.push_back(seg);
  }
  if (out.segments.back().end != last) {
    segs.back().Fail("end", Num(out.segments.back().end) + " s must be " + Num(last) +
                                " s (the stage1_guidance_start event)");
  }
  return out;
}

PropellantMargin LoadMargin(const JsonReader& m, const vehicle::Vehicle& v) {
  m.RejectUnknownFields({"stage", "definition", "burnout_mass_items", "expected"});
  PropellantMargin out;
  out.stage = LoadStageIndex(m, "stage", v);
  out.definition = m.String("definition");
  out.expected = LoadFiniteQuantity(m, "expected", UnitKind::kMass);
  const vehicle::Stage& s = v.stage(out.stage);
  const std::pair<std::string, double> known[] = {{s.name + "_dry_mass", s.dry_mass},
                                                  {"payload_mass", v.payload().mass},
                                                  {s.name + "_residual", s.residual},
                                                  {s.name + "_reserve", s.reserve}};
  out.items = m.Strings("burnout_mass_items");
  if (out.items.empty()) m.Fail("burnout_mass_items", "at least one item is required");
  for (std::size_t k = 0; k < out.items.size(); ++k) {
    const std::string& item = out.items[k];
    bool found = false;
    for (const auto& [name, mass] : known) {
      if (name == item) {
        found = true;
        out.burnout_mass += mass;
      }
    }
    if (!found) {
      std::string list;
      for (const auto& kv : known) list += (list.empty() ? "" : ", ") + kv.first;
      m.Fail("burnout_mass_items", "unknown item '" + item + "' at index " + std::to_string(k) +
                                       " (known: " + list + ")");
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (out.items[j] == item) {
        m.Fail("burnout_mass_items", "item '" + item + "' is listed twice");
      }
    }
  }
  return out;
}

}  // namespace

const char* EventName(EventId id) {
  const int k = static_cast<int>(id);
  return k >= 0 && k < kEventCount ? kEventNames[k] : "?";
}

std::optional<EventId> EventFromName(std::string_view name) {
  for (int k = 0; k < kEventCount; ++k) {
    if (name == kEventNames[k]) return static_cast<EventId>(k);
  }
  return std::nullopt;
}

const char* EventTriggerName(EventTrigger trigger) {
  switch (trigger) {
    case EventTrigger::kTime:
      return "time";
    case EventTrigger::kAfter:
      return "after";
    case EventTrigger::kMaxDynamicPressure:
      return "max_dynamic_pressure";
    case EventTrigger::kAxialAccelerationBelow:
      return "axial_acceleration_below";
    case EventTrigger::kHeatingRateBelow:
      return "heating_rate_below";
    case EventTrigger::kPropellantDepletion:
      return "propellant_depletion";
    case EventTrigger::kGuidanceCutoff:
      return "guidance_cutoff";
  }
  return "?";
}

EventTrigger RequiredTrigger(EventId id) {
  switch (id) {
    case EventId::kMaxQ:
      return EventTrigger::kMaxDynamicPressure;
    case EventId::kStage0Staging:
      return EventTrigger::kAxialAccelerationBelow;
    case EventId::kStage1Ignition:
    case EventId::kSrmSeparation:
    case EventId::kStage12Separation:
    case EventId::kUpperStageSeparation:
      return EventTrigger::kAfter;
    case EventId::kFairingSeparation:
      return EventTrigger::kHeatingRateBelow;
    case EventId::kStage1Shutdown:
      return EventTrigger::kPropellantDepletion;
    case EventId::kStage2Shutdown:
      return EventTrigger::kGuidanceCutoff;
    default:
      return EventTrigger::kTime;
  }
}

gnc::OpenLoopSchedule Stage0Steering::Schedule() const {
  std::vector<gnc::RateSegment> rates;
  rates.push_back({"roll", roll_start, roll_end, Eigen::Vector3d(roll_rate, 0.0, 0.0),
                   Eigen::Vector3d::Zero()});
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const SteeringSegment& g = segments[k];
    rates.push_back({"pitch_yaw_" + std::to_string(k + 1), g.start, g.end,
                     Eigen::Vector3d(0.0, g.pitch_rate, g.yaw_rate),
                     Eigen::Vector3d(0.0, g.pitch_acceleration, g.yaw_acceleration)});
  }
  return gnc::OpenLoopSchedule(std::move(rates));
}

Mission::Mission(std::string name, std::string directory, vehicle::Vehicle vehicle, LaunchSite site,
                 double flight_azimuth, double epoch_earth_rotation_angle,
                 std::array<EventSpec, kEventCount> events, Stage0Steering steering,
                 ParkOrbitTarget park_orbit, BurnoutAim stage1_aim, PropellantMargin margin)
    : name_(std::move(name)),
      directory_(std::move(directory)),
      vehicle_(std::move(vehicle)),
      site_(std::move(site)),
      flight_azimuth_(flight_azimuth),
      epoch_theta_(epoch_earth_rotation_angle),
      events_(events),
      steering_(std::move(steering)),
      park_orbit_(park_orbit),
      stage1_aim_(stage1_aim),
      margin_(std::move(margin)) {}

Mission LoadMissionFromJson(const util::Json& mission_json, const std::string& source,
                            const std::string& directory) {
  const JsonReader root(mission_json, source);
  root.RejectUnknownFields({"name", "vehicle", "launch_site", "flight_azimuth",
                            "epoch_earth_rotation_angle", "events", "stage0_steering", "targets",
                            "propellant_margin", "targeting"});
  const std::string name = root.String("name");
  const std::string vehicle_path = LoadFilePath(root, "vehicle", directory);
  vehicle::Vehicle vehicle = LoadVehicle(vehicle_path);

  const JsonReader ls = root.Object("launch_site");
  ls.RejectUnknownFields({"name", "latitude", "longitude", "height", "pad_heading"});
  LaunchSite site;
  site.name = ls.String("name");
  site.geodetic.latitude = AngleIn(ls, "latitude", -kPi / 2, kPi / 2, false);
  site.geodetic.longitude = AngleIn(ls, "longitude", -kPi, kPi, false);
  site.geodetic.height = LoadFiniteQuantity(ls, "height", UnitKind::kLength);
  site.pad_heading = AngleIn(ls, "pad_heading", 0.0, 2 * kPi, true);
  const double azimuth = AngleIn(root, "flight_azimuth", 0.0, 2 * kPi, true);
  const double theta0 = LoadFiniteQuantity(root, "epoch_earth_rotation_angle", UnitKind::kAngle);

  const std::array<EventSpec, kEventCount> events = LoadEvents(root, vehicle);
  Stage0Steering steering = LoadSteering(root.Object("stage0_steering"), events);

  const JsonReader targets = root.Object("targets");
  targets.RejectUnknownFields({"park_orbit", "stage1_burnout_aim"});
  const JsonReader po = targets.Object("park_orbit");
  po.RejectUnknownFields({"perigee_altitude", "apogee_altitude", "inclination",
                          "longitude_of_ascending_node", "argument_of_perigee",
                          "cutoff_true_anomaly"});
  ParkOrbitTarget park;
  park.perigee_altitude = LoadPositiveQuantity(po, "perigee_altitude", UnitKind::kLength);
  park.apogee_altitude = LoadPositiveQuantity(po, "apogee_altitude", UnitKind::kLength);
  if (park.apogee_altitude < park.perigee_altitude) {
    po.Fail("apogee_altitude", Num(park.apogee_altitude) + " m is below the perigee altitude " +
                                   Num(park.perigee_altitude) + " m");
  }
  park.inclination = AngleIn(po, "inclination", 0.0, kPi, false);
  park.longitude_of_ascending_node = AngleIn(po, "longitude_of_ascending_node", 0.0, 2 * kPi, true);
  park.argument_of_perigee = AngleIn(po, "argument_of_perigee", 0.0, 2 * kPi, true);
  if (po.Has("cutoff_true_anomaly")) {
    park.cutoff_true_anomaly = AngleIn(po, "cutoff_true_anomaly", -kPi / 2, kPi / 2, false);
  }
  const JsonReader aim = targets.Object("stage1_burnout_aim");
  aim.RejectUnknownFields({"radius", "speed", "radius_rate"});
  BurnoutAim stage1_aim;
  stage1_aim.radius = LoadPositiveQuantity(aim, "radius", UnitKind::kLength);
  stage1_aim.speed = LoadPositiveQuantity(aim, "speed", UnitKind::kSpeed);
  stage1_aim.radius_rate = LoadFiniteQuantity(aim, "radius_rate", UnitKind::kSpeed);

  PropellantMargin margin = LoadMargin(root.Object("propellant_margin"), vehicle);

  // The stage 0 mass properties must also cover the stage I propellant burnt between stage I
  // ignition and SRM separation (both timed from the same event).
  const EventSpec& ignition = events[static_cast<std::size_t>(EventId::kStage1Ignition)];
  const EventSpec& separation = events[static_cast<std::size_t>(EventId::kSrmSeparation)];
  if (ignition.reference == separation.reference) {
    const double overlap = std::max(0.0, separation.delay - ignition.delay);
    const double burnt = overlap * vehicle.stage(0).total_flow();
    const double low = vehicle.liftoff_mass() -
                       vehicle.srm().count() * vehicle.srm().propellant_mass() - burnt -
                       (vehicle.payload().mass - vehicle.payload().table_mass);
    const auto& mp = vehicle.model(vehicle::Configuration::kStage0).mass_properties;
    if (mp.mass_min() > low + kMassRangeSlack) {
      root.Fail("events", "srm_separation " + Num(overlap) + " s after stage1_ignition burns " +
                              Num(burnt) +
                              " kg of stage I propellant on the SRMs, below the "
                              "stage0 mass-properties table (it starts at " +
                              Num(mp.mass_min()) + " kg, needed " + Num(low) + " kg)");
    }
  }

  return Mission(name, directory, std::move(vehicle), std::move(site), azimuth, theta0, events,
                 std::move(steering), park, stage1_aim, std::move(margin));
}

Mission LoadMission(const std::string& directory) {
  const std::string path = directory.empty() ? "mission.json" : directory + "/mission.json";
  const util::Json document = util::Json::ReadFile(path);
  return LoadMissionFromJson(document, path, directory);
}

}  // namespace titan::mission
