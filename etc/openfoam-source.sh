#!/bin/bash
# ---------------------------------------------------------------------------
# Functions that set up what the project's wmake builds need on a Debian 12
# machine: Debian's OpenFOAM package (binaries and libraries), and from
# Debian's matching source package only the parts listed in
# etc/openfoam-source-dirs (headers, wmake, run-time etc/ files).
#
# Source after etc/bashrc (it reads WM_PROJECT_DIR, WM_DIR, WM_OPTIONS, ...):
#     . etc/bashrc && . etc/openfoam-source.sh && openfoamSetUp
# Each function is idempotent and silent when its work is already done;
# each returns non-zero (with a message on stderr) when it fails.
# ---------------------------------------------------------------------------

# Where downloads go; the extracted tree is $WM_PROJECT_DIR.
openfoamDownloadDir="$COMPLIANT_SPHERES_DIR/.openfoam/download"
openfoamSourceList="$COMPLIANT_SPHERES_DIR/etc/openfoam-source-dirs"

# Messages go to stderr so that a quiet run prints only what the caller says.
_openfoamSay() { echo "openfoam-source: $*" 1>&2; }

# `apt-get update` at most once per shell.
_openfoamAptUpdated=false
_openfoamAptUpdate()
{
    if [ "$_openfoamAptUpdated" = false ]
    then
        _openfoamSay "apt-get update"
        apt-get update -qq >/dev/null || return 1
        _openfoamAptUpdated=true
    fi
}

# Debian's OpenFOAM and every other package of etc/system-packages.
openfoamInstallPackages()
{
    . "$COMPLIANT_SPHERES_DIR/etc/system-packages.sh" && systemPackagesInstall
}

# The version of Debian's `openfoam` source package that the installed
# binaries were built from (binary 1912.200626-1+b1 -> source 1912.200626-1):
# the headers must match the libraries we link against.
openfoamSourceVersion()
{
    dpkg-query -W -f='${source:Version}' openfoam 2>/dev/null
}

# Make sure apt knows Debian's source packages: add a deb-src entry for the
# mirror and suite of the existing Debian entry when there is none.
openfoamEnableSourceIndex()
{
    if apt-cache showsrc openfoam 2>/dev/null | grep -q '^Package: openfoam$'
    then
        return 0
    fi

    local srcFile=/etc/apt/sources.list.d/debian-src.sources
    if [ ! -f "$srcFile" ]
    then
        local uri suite
        uri="$(sed -n 's/^URIs:[[:space:]]*\([^[:space:]]*\).*/\1/p' \
            /etc/apt/sources.list.d/debian.sources 2>/dev/null | grep -v security | head -n1)"
        suite="$(sed -n 's/^Suites:[[:space:]]*\([^[:space:]]*\).*/\1/p' \
            /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -n1)"
        : "${uri:=http://deb.debian.org/debian}" "${suite:=bookworm}"
        if [ "$(id -u)" != 0 ]
        then
            _openfoamSay "no deb-src entry for Debian; as root, add $srcFile" \
                "(Types: deb-src, URIs: $uri, Suites: $suite, Components: main)"
            return 1
        fi
        _openfoamSay "adding $srcFile ($uri $suite main)"
        cat > "$srcFile" <<EOF
Types: deb-src
URIs: $uri
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
    fi
    _openfoamAptUpdated=false
    _openfoamAptUpdate || return 1
}

# Download Debian's openfoam source package (the upstream tarball, ~45 MB)
# into .openfoam/download unless it is there.
openfoamDownloadSource()
{
    local version
    version="$(openfoamSourceVersion)" || return 1
    local upstream="${version%-*}"
    local orig="$openfoamDownloadDir/openfoam_${upstream}.orig.tar.bz2"
    if [ ! -s "$orig" ]
    then
        openfoamEnableSourceIndex || return 1
        mkdir -p "$openfoamDownloadDir" || return 1
        _openfoamSay "downloading Debian source package openfoam $version"
        local output
        output="$(cd "$openfoamDownloadDir" \
                  && apt-get source -qq --download-only "openfoam=$version" 2>&1)" \
        || {
            echo "$output" 1>&2
            _openfoamSay "apt-get source openfoam=$version failed"
            return 1
        }
    fi
    [ -s "$orig" ] || { _openfoamSay "$orig is missing"; return 1; }
    echo "$orig"
}

# The paths listed in etc/openfoam-source-dirs (first column).
openfoamListedPaths()
{
    sed -e 's/#.*//' "$openfoamSourceList" | awk 'NF { print $1 }'
}

# The listed paths that get an lnInclude directory.
openfoamLnIncludePaths()
{
    sed -e 's/#.*//' "$openfoamSourceList" | awk '$2 == "lnInclude" { print $1 }'
}

# Extract the listed parts of the tree into $WM_PROJECT_DIR. A stamp file
# records the list it was made from, so a changed list extracts afresh.
openfoamExtractSource()
{
    local stamp="$WM_PROJECT_DIR/.compliantSpheres-extracted"
    if [ -f "$stamp" ] && cmp -s "$stamp" "$openfoamSourceList"
    then
        return 0
    fi

    local orig
    orig="$(openfoamDownloadSource)" || return 1

    local patterns=() path
    while read -r path
    do
        # The tarball has one top directory; match it with '*' (which here
        # does not match '/') so that it need not be spelled out.
        patterns+=("*/$path")
    done < <(openfoamListedPaths)

    # A tree from another list (or a broken extraction) is replaced whole
    _openfoamSay "extracting ${#patterns[@]} parts of $(basename "$orig") into $WM_PROJECT_DIR"
    rm -rf "$WM_PROJECT_DIR"
    mkdir -p "$WM_PROJECT_DIR" || return 1
    tar -xjf "$orig" -C "$WM_PROJECT_DIR" --strip-components=1 \
        --wildcards --no-wildcards-match-slash "${patterns[@]}" || return 1
    cp "$openfoamSourceList" "$stamp" || return 1

    # The extracted parts are all the build needs: drop the 45 MB download
    # (a changed list downloads it again, in seconds)
    rm -rf "$openfoamDownloadDir"
}

# Build wmake's helper programs (wmkdepend, lemon) unless built.
openfoamBuildWmake()
{
    local toolDir="$WM_PROJECT_DIR/platforms/tools/$WM_ARCH$WM_COMPILER"
    if [ -x "$toolDir/wmkdepend" ] && [ -x "$toolDir/lemon" ]
    then
        return 0
    fi
    _openfoamSay "building wmake/src"
    "$WM_DIR/src/Allmake" >/dev/null || return 1
}

# Create the lnInclude directories the project's Make/options include.
openfoamLnInclude()
{
    local path missing=()
    while read -r path
    do
        [ -d "$WM_PROJECT_DIR/$path/lnInclude" ] || missing+=("$path")
    done < <(openfoamLnIncludePaths)
    [ "${#missing[@]}" -gt 0 ] || return 0

    _openfoamSay "wmakeLnInclude ${#missing[@]} directories"
    for path in "${missing[@]}"
    do
        # wmakeLnInclude always reports "ln: <dir>" on stderr: keep its
        # output for the failure message only.
        local output
        output="$("$WM_DIR/wmakeLnInclude" -silent "$WM_PROJECT_DIR/$path" 2>&1)" \
            || { echo "$output" 1>&2; _openfoamSay "wmakeLnInclude $path failed"; return 1; }
    done
}

# Everything above, in order.
openfoamSetUp()
{
    openfoamInstallPackages \
    && openfoamExtractSource \
    && openfoamBuildWmake \
    && openfoamLnInclude
}
