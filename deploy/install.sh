#!/usr/bin/env bash
# Install SMDT on a device and enable its role: the cloud, one RSU or one CAV.
#
#   deploy/install.sh [options] cloud | rsu ID | cav ID
#
# Creates the `smdt` system user, a venv under /opt/smdt with the package and the role's extra
# (`smdt[cloud]`, `smdt[rsu]`, `smdt[cav]`; deploy/check_wheels.sh checks a platform), the deployment
# under /etc/smdt (deployment.yaml plus the network, DBC and angle files next to it), the
# systemd units, and enables the unit of the role. Running it again changes only what differs.
set -euo pipefail

usage() {
    cat <<'TXT'
usage: install.sh [--dry-run] [--config FILE] [--prefix DIR] [--root DIR] [--skip-venv]
                  [--no-start] cloud | rsu ID | cav ID

  --dry-run      print what would be done, change nothing
  --config FILE  deployment YAML to install (default: deploy/field.yaml of this checkout)
  --prefix DIR   where the venv goes (default: /opt/smdt)
  --root DIR     install into DIR as the file-system root (images, tests); implies --no-start
  --skip-venv    do not create or update the venv (it is provisioned separately)
  --no-start     install and enable nothing with systemctl
TXT
}

here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/.." && pwd)
dry=0 skip_venv=0 start=1 root="" prefix=/opt/smdt config="$here/field.yaml"
while [ $# -gt 0 ]; do
    case "$1" in
        --dry-run) dry=1 ;;
        --config) config=${2:?--config needs a file}; shift ;;
        --prefix) prefix=${2:?--prefix needs a directory}; shift ;;
        --root) root=${2:?--root needs a directory}; start=0; shift ;;
        --skip-venv) skip_venv=1 ;;
        --no-start) start=0 ;;
        -h|--help) usage; exit 0 ;;
        -*) echo "install.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
        *) break ;;
    esac
    shift
done

role=${1:-}
id=${2:-}
case "$role" in
    cloud) [ -z "$id" ] || { echo "install.sh: 'cloud' takes no ID" >&2; exit 2; }
           unit=smdt-cloud.service ;;
    rsu|cav) [ -n "$id" ] || { echo "install.sh: '$role' needs a device ID" >&2; exit 2; }
             [[ "$id" =~ ^[A-Za-z0-9_.-]+$ ]] || { echo "install.sh: bad ID '$id'" >&2; exit 2; }
             unit="smdt-$role@$id.service" ;;
    *) usage >&2; exit 2 ;;
esac
[ -f "$config" ] || { echo "install.sh: no deployment file $config" >&2; exit 2; }
if [ "$dry" -eq 0 ] && [ -z "$root" ] && [ "$(id -u)" -ne 0 ]; then
    echo "install.sh: run as root (or use --dry-run / --root)" >&2
    exit 2
fi

etc="$root/etc/smdt"
units="$root/etc/systemd/system"
venv="$root$prefix/venv"

run() {
    if [ "$dry" -eq 1 ]; then
        printf 'would run: %s\n' "$*"
    else
        printf 'run: %s\n' "$*"
        "$@"
    fi
}

# Copy a file only when it differs; the previous version is kept as FILE.bak.
place() {
    local from=$1 to=$2 mode=$3
    if [ -f "$to" ] && cmp -s "$from" "$to"; then
        printf 'unchanged: %s\n' "$to"
        return
    fi
    [ -f "$to" ] && run cp -p "$to" "$to.bak"
    run install -m "$mode" "$from" "$to"
}

echo "SMDT install: role=$role${id:+ id=$id} unit=$unit config=$config root=${root:-/}"

# 1. The service user (daemons never run as root).
if [ -z "$root" ]; then
    if getent passwd smdt >/dev/null; then
        echo "unchanged: user smdt"
    else
        run useradd --system --user-group --home-dir /var/lib/smdt --no-create-home \
            --shell /usr/sbin/nologin smdt
    fi
fi

# 2. The venv with the package.
if [ "$skip_venv" -eq 0 ]; then
    if [ -x "$venv/bin/python" ]; then
        echo "unchanged: venv $venv"
    else
        run python3 -m venv "$venv"
    fi
    # the role's extra only: a vehicle gets no web server, a roadside unit no CAN stack
    run "$venv/bin/python" -m pip install --quiet --upgrade "$src[$role]"
fi

# 3. The deployment: the YAML as deployment.yaml, and the data files beside it.
[ -d "$etc" ] && echo "unchanged: $etc" || run install -d -m 0755 "$etc"
place "$config" "$etc/deployment.yaml" 0644
shopt -s nullglob
for data in "$(dirname "$config")"/*.net.xml "$(dirname "$config")"/*.dbc \
            "$(dirname "$config")"/*.csv; do
    place "$data" "$etc/$(basename "$data")" 0644
done
if [ "$skip_venv" -eq 0 ] && [ "$dry" -eq 0 ]; then
    run "$venv/bin/smdt" validate "$etc/deployment.yaml"
    if [ "$role" != cloud ]; then
        run "$venv/bin/python" -c "import sys; from smdt.config import load_deployment as l; \
d = l(sys.argv[1]); (d.rsu if sys.argv[2] == 'rsu' else d.cav)(sys.argv[3])" \
            "$etc/deployment.yaml" "$role" "$id"
    fi
else
    echo "would check: smdt validate $etc/deployment.yaml and that $role '$id' is in it"
fi

# 4. The units.
[ -d "$units" ] && echo "unchanged: $units" || run install -d -m 0755 "$units"
for file in "$src"/systemd/*.service; do
    place "$file" "$units/$(basename "$file")" 0644
done

# 4b. A vehicle's CAN bitrate belongs to the interface, not to python-can (which ignores it on
# socketcan): systemd-networkd sets it from the deployment ([CAN] BitRate=, systemd.network(5));
# the CAV daemon refuses a bus running at another rate.
py="$venv/bin/python"
[ -x "$py" ] || py=${PYTHON:-python3}
if [ "$role" = cav ]; then
    if can=$("$py" -c "import sys; from smdt.config import load_deployment as l; \
c = l(sys.argv[1]).cav(sys.argv[2]).can; \
print(c.channel, c.bitrate) if c is not None and c.interface == 'socketcan' else None" \
            "$config" "$id" 2>/dev/null) && [ -n "$can" ]; then
        read -r channel bitrate <<<"$can"
        network="$root/etc/systemd/network"
        [ -d "$network" ] && echo "unchanged: $network" || run install -d -m 0755 "$network"
        tmp=$(mktemp)
        printf '# written by SMDT install.sh from %s\n[Match]\nName=%s\n\n[CAN]\nBitRate=%s\n' \
            "$(basename "$config")" "$channel" "$bitrate" >"$tmp"
        place "$tmp" "$network/80-smdt-$channel.network" 0644
        rm -f "$tmp"
        if [ "$start" -eq 1 ]; then run systemctl restart systemd-networkd; fi
    else
        echo "not written: the CAN bitrate file (no socketcan bus for $id, or smdt not importable by $py)"
    fi
fi

# 5. Enable and start the role's unit.
if [ "$start" -eq 1 ]; then
    run systemctl daemon-reload
    run systemctl enable --now "$unit"
else
    echo "not started: $unit (enable with: systemctl enable --now $unit)"
fi
echo "done: $unit"
