# shellcheck shell=bash
# The secure deployment for launch scripts (source it; docs/security.md):
#   lg_secure_credentials REPO BUILD_DIR  makes sure the credentials exist, in
#       $LEANGUARD_SECURITY_DIR or else BUILD_DIR/security (launch_scripts/make_certs.sh when a
#       file is missing), and exports LEANGUARD_SECURITY_DIR, which every LeanGuard process
#       reads like its --secure flag; and, unless LEANGUARD_DDS_PROFILE names one, the
#       participant profile localhost_udp (below). Returns make_certs.sh's exit code on failure.
lg_secure_credentials() {
  local repo="$1" dir="${LEANGUARD_SECURITY_DIR:-$2/security}" name missing=0
  for name in identity_ca.pem permissions_ca.pem governance.p7s; do
    [ -s "$dir/$name" ] || missing=1
  done
  for name in plant road_map risk_estimator warning_arbiter recorder health_monitor; do
    [ -s "$dir/$name/cert.pem" ] && [ -s "$dir/$name/key.pem" ] &&
      [ -s "$dir/$name/permissions.p7s" ] || missing=1
  done
  if [ "$missing" = 1 ]; then
    "$repo/launch_scripts/make_certs.sh" --out "$dir" || return $?
  fi
  LEANGUARD_SECURITY_DIR="$(cd "$dir" && pwd)"
  # Shared memory plus UDP on 127.0.0.1, discovery over UDP. With the shared-memory-only
  # localhost profile, secured start-ups on this machine left one pair of participants
  # unmatched for good in about half the runs of a scenario (docs/security.md, "Known
  # problem"); with localhost_udp none did.
  LEANGUARD_DDS_PROFILE="${LEANGUARD_DDS_PROFILE:-localhost_udp}"
  export LEANGUARD_SECURITY_DIR LEANGUARD_DDS_PROFILE
}
