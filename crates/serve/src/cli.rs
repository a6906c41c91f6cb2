//! `petal serve [FILE.node|FILE.poly] [--port N] [--listen ADDR] ...`: the
//! command line of the server, shared by `petal serve` and `petal-serve`.

use std::io::Write;
use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::time::Duration;

use crate::Config;

/// `petal serve -h`.
pub const USAGE: &str = "\
petal serve [FILE.node|FILE.poly] [--port N] [--listen ADDR:PORT] [--allow-host NAME]
            [--session-timeout SECONDS] [--max-upload BYTES] [--max-vertices N]

Starts the interactive page on http://127.0.0.1:8040/ (or the port given)
and prints its address. Each page opens FILE (the flower sample without
one) and changes it under the mouse: click to insert a vertex, click a
vertex to delete it, drag between vertices to insert an edge, drag in empty
space for an edge between two new points, click an edge to delete it
keeping its ends, shift-click to delete it with them; refine step by step.

  --port N             Listen on 127.0.0.1:N (0: any free port).
  --listen ADDR:PORT   Listen on another address (another machine can then
                       reach the page: only on a network you trust).
  --allow-host NAME    A further name the page may be reached by (checked
                       against the Host header, against DNS rebinding).
  --session-timeout S  Drop a page's mesh after S idle seconds (1800).
  --max-upload BYTES   The largest file a page may open (67108864).
  --max-vertices N     The most vertices a file opened on a page may have
                       (1000000).
";

/// Reads the arguments after `serve` into a configuration; `None` for
/// `-h`.
///
/// # Errors
/// A message naming the argument that is wrong.
pub fn parse_args(args: &[String]) -> Result<Option<Config>, String> {
    let mut config = Config::default();
    let mut port = None;
    let mut listen = None;
    let mut file = None;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let mut value = |what: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{arg} needs {what}"))
        };
        match arg.as_str() {
            "-h" | "--help" => return Ok(None),
            "--port" => {
                let v = value("a port number")?;
                port = Some(
                    v.parse::<u16>()
                        .map_err(|_| format!("--port {v}: not a port number"))?,
                );
            }
            "--listen" => {
                let v = value("an address such as 0.0.0.0:8040")?;
                listen =
                    Some(v.parse::<SocketAddr>().map_err(|_| {
                        format!("--listen {v}: not an address such as 0.0.0.0:8040")
                    })?);
            }
            "--allow-host" => config.allowed_hosts.push(value("a host name")?),
            "--session-timeout" => {
                let v = value("a number of seconds")?;
                let s: u64 = v.parse().ok().filter(|&s| s > 0).ok_or_else(|| {
                    format!("--session-timeout {v}: not a positive number of seconds")
                })?;
                config.session_timeout = Duration::from_secs(s);
            }
            "--max-upload" => {
                let v = value("a number of bytes")?;
                config.max_upload =
                    v.parse().ok().filter(|&n: &usize| n > 0).ok_or_else(|| {
                        format!("--max-upload {v}: not a positive number of bytes")
                    })?;
            }
            "--max-vertices" => {
                let v = value("a number of vertices")?;
                config.max_vertices = v
                    .parse()
                    .ok()
                    .filter(|&n: &usize| n > 0)
                    .ok_or_else(|| format!("--max-vertices {v}: not a positive number"))?;
            }
            s if s.starts_with('-') => return Err(format!("unknown option {s} (petal serve -h)")),
            s => {
                if file.replace(s.to_string()).is_some() {
                    return Err("petal serve opens one file".into());
                }
            }
        }
    }
    config.listen = match (listen, port) {
        (Some(_), Some(_)) => return Err("give --port or --listen, not both".into()),
        (Some(addr), None) => addr,
        (None, Some(p)) => SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), p),
        (None, None) => config.listen,
    };
    if let Some(path) = file {
        let text = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
        // Refuse a bad file now, not at the first page.
        crate::files::mesh_of_file(&path, &text)?;
        let name = std::path::Path::new(&path)
            .file_name()
            .map_or(path.clone(), |n| n.to_string_lossy().into_owned());
        config.initial = Some((name, text));
    }
    Ok(Some(config))
}

/// Runs `petal serve` with the arguments after `serve`: prints the
/// address, then serves until the process ends.
///
/// # Errors
/// Bad arguments, a file that does not read, an address that cannot be
/// bound.
pub fn run(args: &[String], out: &mut dyn Write) -> Result<(), String> {
    let Some(config) = parse_args(args)? else {
        let _ = write!(out, "{USAGE}");
        return Ok(());
    };
    let outward = !config.listen.ip().is_loopback();
    let running = crate::spawn(config.clone()).map_err(|e| format!("{}: {e}", config.listen))?;
    let address = running.address();
    let _ = writeln!(out, "petal serve: http://{address}/");
    if outward {
        let _ = writeln!(
            out,
            "petal serve: listening beyond this machine; anyone who can reach {address} can use the page"
        );
    }
    let _ = out.flush();
    running
        .wait()
        .map_err(|e| format!("the server stopped: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn switches_read_as_documented() {
        let c = parse_args(&args(
            "--port 0 --session-timeout 5 --allow-host mesh.lan --max-vertices 500",
        ))
        .unwrap()
        .unwrap();
        assert_eq!(c.listen, "127.0.0.1:0".parse().unwrap());
        assert_eq!(c.session_timeout, Duration::from_secs(5));
        assert_eq!(c.allowed_hosts, vec!["mesh.lan".to_string()]);
        assert_eq!(c.max_vertices, 500);
        assert!(parse_args(&args("-h")).unwrap().is_none());
        for (bad, says) in [
            ("--port x", "not a port"),
            ("--port", "needs"),
            ("--listen nowhere", "not an address"),
            ("--port 1 --listen 0.0.0.0:2", "not both"),
            ("--frobnicate", "unknown option"),
            ("--session-timeout 0", "positive"),
            ("/no/such/file.poly", "/no/such/file.poly"),
        ] {
            let e = parse_args(&args(bad)).unwrap_err();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }
}
