# shellcheck shell=bash
# lcl_serve_dir DIR LOG: serves DIR on 127.0.0.1 at a free port (python3
# http.server, its output in LOG) until the calling script exits, and waits
# until it answers. Sets LCL_PORT.
lcl_serve_dir() {
    local dir=$1 log=$2
    LCL_PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
    python3 -m http.server --directory "$dir" --bind 127.0.0.1 "$LCL_PORT" >"$log" 2>&1 &
    LCL_SERVER_PID=$!
    trap 'kill "$LCL_SERVER_PID" 2>/dev/null || true' EXIT
    for _ in $(seq 1 50); do
        if python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$LCL_PORT/')" 2>/dev/null; then
            return 0
        fi
        sleep 0.1
    done
    echo "serving $dir: no answer on port $LCL_PORT (see $log)" >&2
    return 1
}
