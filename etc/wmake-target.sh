#!/bin/bash
# ---------------------------------------------------------------------------
# wmakeTarget DIR: build one wmake target (a library or an application,
# whichever DIR/Make/files declares) with its output in a log file, and say
# only what matters: nothing when the target was up to date, one line when
# it was (re)built, the end of the log when the build failed.
#
# Source after etc/bashrc. Logs: platforms/$WM_OPTIONS/log/<target>.log.
# Sets wmakeTargetBuilt=true when the target changed.
# ---------------------------------------------------------------------------

wmakeTargetBuilt=false

# The file Make/files declares ($(VAR) expanded; libraries get .so).
wmakeTargetFile()
{
    local line kind
    line="$(sed -n 's/^[[:space:]]*\(LIB\|EXE\)[[:space:]]*=[[:space:]]*//p' "$1/Make/files" | head -n1)"
    kind="$(sed -n 's/^[[:space:]]*\(LIB\|EXE\)[[:space:]]*=.*/\1/p' "$1/Make/files" | head -n1)"
    [ -n "$line" ] || return 1
    # $(NAME) -> value of NAME in the environment
    while [[ "$line" =~ \$\(([A-Za-z_][A-Za-z_0-9]*)\) ]]
    do
        local name="${BASH_REMATCH[1]}"
        line="${line//\$($name)/${!name:-}}"
    done
    if [ "$kind" = LIB ]
    then
        echo "$line.so"
    else
        echo "$line"
    fi
}

wmakeTarget()
{
    local dir="$1"
    local target
    target="$(wmakeTargetFile "$dir")" \
        || { echo "wmakeTarget: no LIB or EXE in $dir/Make/files" 1>&2; return 1; }

    local name="${target##*/}"
    local logDir="$COMPLIANT_SPHERES_DIR/platforms/$WM_OPTIONS/log"
    local log="$logDir/$name.log"
    mkdir -p "$logDir" || return 1

    local before=""
    [ -e "$target" ] && before="$(stat -c %.9Y.%s "$target")"

    local kind=""
    case "$target" in (*.so) kind=libso ;; esac

    # Dependency files naming a header that is gone (moved or removed by an update of the
    # checkout) stop make with "No rule to make target": drop that target's objects to rebuild.
    local objects="$dir/Make/$WM_OPTIONS"
    if [ -d "$objects" ]
    then
        local header
        for header in $(cat $(find "$objects" -name '*.dep') /dev/null | tr ' \\' '\n\n' | grep '\.H$' | grep -v '^\$' | sort -u)
        do
            if [ ! -e "$dir/$header" ] && [ ! -e "$header" ]
            then
                rm -rf "$objects" "$dir/lnInclude"
                break
            fi
        done
    fi

    if ! wmake $kind "$dir" > "$log" 2>&1 || [ ! -e "$target" ]
    then
        echo "compliantSpheres: building $name failed; the end of $log:" 1>&2
        tail -n 40 "$log" 1>&2
        return 1
    fi

    if [ "$(stat -c %.9Y.%s "$target")" != "$before" ]
    then
        wmakeTargetBuilt=true
        local warnings
        warnings="$(grep -c 'warning:' "$log")"
        echo "compliantSpheres: built ${target#"$COMPLIANT_SPHERES_DIR"/}" \
            "($warnings compiler warnings; log: ${log#"$COMPLIANT_SPHERES_DIR"/})"
    fi
}
