#!/bin/bash
# ---------------------------------------------------------------------------
# Install the Debian packages of etc/system-packages that are missing: once,
# and silently when nothing is missing. Without root (or when apt fails) it
# stops with one line naming the packages and the command that installs them.
#
# Source, then call:    . etc/system-packages.sh && systemPackagesInstall
# Or run:               etc/system-packages.sh          (--list: the names)
# ---------------------------------------------------------------------------

_systemPackagesList="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/system-packages"

# The package names of etc/system-packages (first word of each line).
systemPackagesNames()
{
    sed -e 's/#.*//' "$_systemPackagesList" | awk 'NF { print $1 }'
}

# The listed packages dpkg does not have installed.
systemPackagesMissing()
{
    local name
    for name in $(systemPackagesNames)
    do
        [ "$(dpkg-query -W -f='${db:Status-Status}' "$name" 2>/dev/null)" = installed ] \
            || echo "$name"
    done
}

systemPackagesInstall()
{
    local missing
    missing="$(systemPackagesMissing | tr '\n' ' ')"
    missing="${missing% }"
    [ -n "$missing" ] || return 0
    local command="apt-get install --no-install-recommends $missing"
    if [ "$(id -u)" != 0 ]
    then
        echo "system-packages: missing Debian packages: $missing; as root run: $command" 1>&2
        return 1
    fi
    echo "system-packages: apt-get install $missing" 1>&2
    # shellcheck disable=SC2086
    if ! { apt-get update -qq >/dev/null 2>&1 \
           && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
                  --no-install-recommends $missing >/dev/null 2>&1; }
    then
        echo "system-packages: could not install $missing (no network or no Debian" \
             "repository?); install them with: $command" 1>&2
        return 1
    fi
}

if [ "${BASH_SOURCE[0]}" = "$0" ]
then
    case "${1:-}" in
        --list) systemPackagesNames ;;
        "") systemPackagesInstall ;;
        *) sed -n '3,8p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
    esac
fi
