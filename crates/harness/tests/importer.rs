//! The importer on corrupted copies of the real DualArmDynamics.fmu: each defect is an error
//! naming the file and the cause, nothing is written outside the unpack directory, no crash.

mod common;

use common::*;
use hydroarm_fmi2_import::{Fmu, UnpackLimits};

fn open_err(path: &std::path::Path) -> String {
    match Fmu::open_temp(path) {
        Ok(_) => panic!("{} opened although it is defective", path.display()),
        Err(e) => {
            println!("{e}");
            assert!(e.contains(&path.display().to_string()), "the error names the file: {e}");
            e
        }
    }
}

#[test]
fn the_real_fmu_opens_and_resolves_variables_by_name() {
    let fmu = Fmu::open_temp(&plant_fmu()).unwrap();
    let v = fmu.variable("arm_left.tip.F_n").unwrap();
    assert_eq!(v.kind.type_name(), "Real");
    assert_eq!(v.causality, hydroarm_fmi2_schema::Causality::Output);
    let e = fmu.variable("arm_left.tip.no_such").unwrap_err();
    println!("{e}");
    assert!(e.contains("DualArmDynamics.fmu") && e.contains("arm_left.tip.no_such"), "{e}");
    let inst = fmu.instantiate("plant", false).unwrap();
    inst.initialize(0.0, Some(1.0)).unwrap();
    inst.do_step(0.0, 1e-3).unwrap();
    let unpacked = fmu.unpacked.clone();
    drop(inst);
    drop(fmu);
    assert!(!unpacked.exists(), "the temporary unpack directory is removed on drop");
}

#[test]
fn a_corrupted_zip_is_an_error() {
    let dir = scratch("corrupt");
    let bytes = std::fs::read(plant_fmu()).unwrap();
    // Truncated: no central directory.
    let p = dir.join("truncated.fmu");
    std::fs::write(&p, &bytes[..bytes.len() / 2]).unwrap();
    let e = open_err(&p);
    assert!(e.contains("not a valid zip archive"), "{e}");
    // Deflate streams overwritten in the middle: the central directory is intact, an entry
    // fails to inflate or its CRC does not match.
    let mut b = bytes.clone();
    let n = b.len();
    for x in &mut b[n / 4..n / 2] {
        *x ^= 0x5a;
    }
    let p = dir.join("garbled.fmu");
    std::fs::write(&p, &b).unwrap();
    let e = open_err(&p);
    assert!(e.contains("corrupted entry") || e.contains("not a valid zip") || e.contains("modelDescription"), "{e}");
}

#[test]
fn zip_slip_absolute_paths_and_links_are_rejected() {
    let dir = scratch("slip");
    let real = entries(&plant_fmu());
    for (case, name) in [("dotdot", "../../hydroarm-zip-slip.txt"), ("nested", "resources/../../hydroarm-zip-slip.txt"), ("absolute", "/tmp/hydroarm-zip-slip.txt")] {
        let mut es = real.clone();
        es.push((name.to_string(), b"escaped".to_vec()));
        let p = dir.join(format!("{case}.fmu"));
        write_zip(&p, &es, &[]);
        let e = open_err(&p);
        assert!(e.contains("unsafe entry path"), "{case}: {e}");
    }
    assert!(!dir.join("../hydroarm-zip-slip.txt").exists() && !std::path::Path::new("/tmp/hydroarm-zip-slip.txt").exists());
    let p = dir.join("link.fmu");
    write_zip(&p, &real, &[("resources/passwd", "/etc/passwd")]);
    let e = open_err(&p);
    assert!(e.contains("symbolic link"), "{e}");
}

#[test]
fn absurd_sizes_are_rejected() {
    let dir = scratch("bomb");
    let mut es = entries(&plant_fmu());
    // 64 MiB of zeros deflate to about 64 KiB; the limit below is 16 MiB per entry.
    es.push(("resources/zeros.bin".into(), vec![0u8; 64 << 20]));
    let p = dir.join("bomb.fmu");
    write_zip(&p, &es, &[]);
    let limits = UnpackLimits { max_entry: 16 << 20, ..UnpackLimits::default() };
    let e = Fmu::open_with(&p, &dir.join("out"), limits).err().expect("a 64 MiB entry beyond a 16 MiB limit");
    println!("{e}");
    assert!(e.contains("resources/zeros.bin") && e.contains("limit"), "{e}");
}

#[test]
fn a_missing_binary_is_an_error() {
    let dir = scratch("nobinary");
    let es: Vec<_> = entries(&plant_fmu()).into_iter().filter(|(n, _)| !n.starts_with("binaries/")).collect();
    let p = dir.join("nobinary.fmu");
    write_zip(&p, &es, &[]);
    let e = open_err(&p);
    assert!(e.contains("no binary for this platform") && e.contains("binaries/linux64/DualArmDynamics.so"), "{e}");
}

fn with_model_description(name: &str, edit: impl Fn(&str) -> String) -> std::path::PathBuf {
    let dir = scratch(name);
    let es: Vec<_> = entries(&plant_fmu())
        .into_iter()
        .map(|(n, b)| if n == "modelDescription.xml" { (n, edit(&String::from_utf8(b).unwrap()).into_bytes()) } else { (n, b) })
        .collect();
    let p = dir.join(format!("{name}.fmu"));
    write_zip(&p, &es, &[]);
    p
}

#[test]
fn a_wrong_guid_fails_at_instantiation_with_the_fmus_message() {
    let p = with_model_description("guid", |xml| {
        let a = xml.find("guid=\"").unwrap() + 6;
        let b = a + xml[a..].find('"').unwrap();
        format!("{}{{00000000-0000-0000-0000-000000000000}}{}", &xml[..a], &xml[b..])
    });
    let fmu = Fmu::open_temp(&p).unwrap();
    let e = fmu.instantiate("plant", false).err().expect("the FMU refuses a foreign GUID");
    println!("{e}");
    assert!(e.contains("guid.fmu") && e.contains("GUID") && e.contains("does not match"), "{e}");
}

#[test]
fn fmi_version_and_cosimulation_are_checked() {
    let p = with_model_description("version", |xml| xml.replacen("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"", 1));
    let e = open_err(&p);
    assert!(e.contains("fmiVersion"), "{e}");
    let p = with_model_description("nocs", |xml| {
        let a = xml.find("<CoSimulation").unwrap();
        let b = a + xml[a..].find("/>").unwrap() + 2;
        format!("{}<ModelExchange modelIdentifier=\"DualArmDynamics\"/>{}", &xml[..a], &xml[b..])
    });
    let e = open_err(&p);
    assert!(e.contains("CoSimulation") || e.contains("bad modelDescription"), "{e}");
}

/// Total size of the files under `dir` (links not followed).
fn tree_bytes(dir: &std::path::Path) -> u64 {
    let mut n = 0;
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let m = std::fs::symlink_metadata(e.path()).unwrap();
        n += if m.is_dir() { tree_bytes(&e.path()) } else { m.len() };
    }
    n
}

/// Rewrites the declared uncompressed size of entry `name` (local header and central
/// directory) to `size`: an archive that lies about what it inflates to.
fn lie_about_size(zip: &mut [u8], name: &str, size: u32) {
    let u16_at = |b: &[u8], i: usize| u16::from_le_bytes([b[i], b[i + 1]]) as usize;
    let u32_at = |b: &[u8], i: usize| u32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]) as usize;
    let mut patched = 0;
    let mut p = 0;
    while p + 46 <= zip.len() {
        if zip[p..p + 4] == [0x50, 0x4b, 0x01, 0x02] {
            let n = u16_at(zip, p + 28);
            if &zip[p + 46..p + 46 + n] == name.as_bytes() {
                zip[p + 24..p + 28].copy_from_slice(&size.to_le_bytes());
                let local = u32_at(zip, p + 42);
                assert_eq!(zip[local..local + 4], [0x50, 0x4b, 0x03, 0x04]);
                zip[local + 22..local + 26].copy_from_slice(&size.to_le_bytes());
                patched += 1;
            }
        }
        p += 1;
    }
    assert_eq!(patched, 1, "{name} patched once");
}

/// The compressed size of entry `name` as the central directory says.
fn compressed_size(path: &std::path::Path, name: &str) -> u64 {
    zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap().by_name(name).unwrap().compressed_size()
}

#[test]
fn a_zip_bomb_stops_at_the_compression_ratio_limit_even_when_it_lies_about_its_size() {
    let dir = scratch("ratio-bomb");
    let mut es = entries(&plant_fmu());
    let real_bytes: u64 = es.iter().map(|(_, b)| b.len() as u64).sum();
    // 256 MiB of zeros deflate to about 256 KiB (1000:1); declared as 1000 bytes.
    es.insert(0, ("resources/zeros.bin".into(), vec![0u8; 256 << 20]));
    let p = dir.join("bomb.fmu");
    write_zip(&p, &es, &[]);
    let mut bytes = std::fs::read(&p).unwrap();
    lie_about_size(&mut bytes, "resources/zeros.bin", 1000);
    std::fs::write(&p, &bytes).unwrap();
    let compressed = compressed_size(&p, "resources/zeros.bin");
    let out = dir.join("out");
    let e = Fmu::open_with(&p, &out, UnpackLimits::default()).err().expect("a 1000:1 entry");
    let written = tree_bytes(&out);
    let budget = 200 * compressed;
    println!("{} byte archive, entry compressed to {compressed} bytes: {written} bytes written (budget 200 x {compressed} = {budget}), real FMU entries {real_bytes} bytes: {e}", bytes.len());
    assert!(e.contains("bomb.fmu") && e.contains("resources/zeros.bin") && e.contains("compression-ratio limit") && e.contains("200 times"), "{e}");
    // It stops at the budget: exactly 200 x the compressed size written, nothing more.
    assert_eq!(written, budget, "bytes written");
}

#[test]
fn the_total_budget_is_counted_on_inflated_bytes_and_stops_at_the_budget() {
    let dir = scratch("total-bomb");
    let mut es = entries(&plant_fmu());
    // 4 MiB that do not compress (an LCG's high bytes), declared as 1000 bytes.
    let mut x = 0x1234_5678_u64;
    let noise: Vec<u8> = (0..4 << 20)
        .map(|_| {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (x >> 56) as u8
        })
        .collect();
    es.insert(0, ("resources/noise.bin".into(), noise));
    let p = dir.join("total.fmu");
    write_zip(&p, &es, &[]);
    let mut bytes = std::fs::read(&p).unwrap();
    lie_about_size(&mut bytes, "resources/noise.bin", 1000);
    std::fs::write(&p, &bytes).unwrap();
    let limits = UnpackLimits { max_total: 2 << 20, ..UnpackLimits::default() };
    let out = dir.join("out");
    let e = Fmu::open_with(&p, &out, limits).err().expect("4 MiB beyond a 2 MiB budget");
    let written = tree_bytes(&out);
    println!("{written} bytes written with a budget of {}: {e}", limits.max_total);
    assert!(e.contains("resources/noise.bin") && e.contains("limit of 2097152 bytes in total"), "{e}");
    assert_eq!(written, limits.max_total, "stops at the budget, not after");
    // The honest declaration of the same archive is refused before anything is written.
    let p2 = dir.join("honest.fmu");
    write_zip(&p2, &es, &[]);
    let out2 = dir.join("out2");
    let e = Fmu::open_with(&p2, &out2, limits).err().expect("declared beyond the budget");
    assert!(e.contains("declare") && e.contains("2097152"), "{e}");
    assert_eq!(tree_bytes(&out2), 0);
}

#[test]
fn too_many_entries_and_duplicate_entries_are_refused() {
    let dir = scratch("entries");
    let real = entries(&plant_fmu());
    let mut many = real.clone();
    for i in 0..10_000 {
        many.push((format!("resources/e{i}"), Vec::new()));
    }
    let p = dir.join("many.fmu");
    write_zip(&p, &many, &[]);
    let e = open_err(&p);
    assert!(e.contains("10003 entries, more than the limit of 10000"), "{e}");
    let md = real.iter().find(|(n, _)| n == "modelDescription.xml").unwrap().1.clone();
    for (case, dup) in [("same", "modelDescription.xml"), ("dot", "./modelDescription.xml"), ("case", "ModelDescription.XML"), ("slashes", "binaries//linux64/DualArmDynamics.so")] {
        let mut es = real.clone();
        // The zip writer refuses an exact duplicate: written under another name of the same
        // length, then renamed in the local header and the central directory.
        let placeholder = if case == "same" { "zodelDescription.xml" } else { dup };
        es.push((placeholder.to_string(), md.clone()));
        let p = dir.join(format!("dup-{case}.fmu"));
        write_zip(&p, &es, &[]);
        if case == "same" {
            let mut b = std::fs::read(&p).unwrap();
            let mut renamed = 0;
            for i in 0..b.len() - placeholder.len() {
                if &b[i..i + placeholder.len()] == placeholder.as_bytes() {
                    b[i] = b'm';
                    renamed += 1;
                }
            }
            assert_eq!(renamed, 2);
            std::fs::write(&p, &b).unwrap();
        }
        let e = open_err(&p);
        // The zip reader itself refuses an exact duplicate name; the importer refuses the rest.
        assert!((e.contains("duplicate entry") || e.contains("Duplicate filename")) && e.contains(dup), "{case}: {e}");
    }
}

#[test]
fn oversized_model_descriptions_are_refused() {
    let md = String::from_utf8(entries(&plant_fmu()).into_iter().find(|(n, _)| n == "modelDescription.xml").unwrap().1).unwrap();
    let at = md.find("</ModelVariables>").unwrap();
    let extra = |n: usize, pad: usize| {
        let mut s = String::new();
        for i in 0..n {
            s += &format!("<ScalarVariable name=\"x{i}{}\" valueReference=\"{}\" causality=\"local\"><Real/></ScalarVariable>\n", "p".repeat(pad), 100_000 + i);
        }
        format!("{}{s}{}", &md[..at], &md[at..])
    };
    // 100,001 extra variables in under 16 MiB: refused by the count.
    let p = with_model_description("many-vars", |_| extra(100_001, 0));
    let e = open_err(&p);
    assert!(e.contains("100000 ScalarVariable"), "{e}");
    // Over 16 MiB: refused by the size, after reading at most 16 MiB + 1 byte.
    let p = with_model_description("huge-md", |_| extra(150_000, 40));
    let e = open_err(&p);
    assert!(e.contains("modelDescription.xml") && e.contains("limit of 16777216 bytes"), "{e}");
}

/// The names the old scheme used: `$TMPDIR/hydroarm-fmu-<pid>-<n>-<stem>`.
fn old_scheme_dir(n: usize) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("hydroarm-fmu-{}-{n}-DualArmDynamics", std::process::id()))
}

#[test]
fn pre_planted_directories_and_links_are_never_written_through() {
    use std::os::unix::fs::{symlink, MetadataExt, PermissionsExt};
    let dir = scratch("planted");
    let victim = dir.join("victim.txt");
    std::fs::write(&victim, "the victim's file").unwrap();
    let planted: Vec<_> = (0..64).map(old_scheme_dir).collect();
    for d in &planted {
        let _ = std::fs::remove_dir_all(d);
        std::fs::create_dir_all(d.join("binaries/linux64")).unwrap();
        symlink(&victim, d.join("modelDescription.xml")).unwrap();
        symlink(&victim, d.join("binaries/linux64/DualArmDynamics.so")).unwrap();
    }
    let listing = |d: &std::path::Path| {
        let mut v: Vec<_> = std::fs::read_dir(d).unwrap().map(|e| e.unwrap().file_name()).collect();
        v.sort();
        v
    };
    let fmus: Vec<Fmu> = (0..4).map(|_| Fmu::open_temp(&plant_fmu()).unwrap()).collect();
    for f in &fmus {
        assert!(!planted.contains(&f.unpacked), "{} is a planted directory", f.unpacked.display());
        let m = std::fs::symlink_metadata(&f.unpacked).unwrap();
        assert!(m.file_type().is_dir(), "a real directory, not a link");
        assert_eq!(m.permissions().mode() & 0o7777, 0o700, "{}", f.unpacked.display());
        assert_eq!(m.uid(), libc_geteuid());
        let name = f.unpacked.file_name().unwrap().to_str().unwrap().to_string();
        assert_eq!(hydroarm_fmi2_import::unpack::stale_name_pid(&name), Some(std::process::id()), "{name}");
        for e in ["modelDescription.xml", "binaries/linux64/DualArmDynamics.so"] {
            let m = std::fs::symlink_metadata(f.unpacked.join(e)).unwrap();
            assert!(m.file_type().is_file() && m.permissions().mode() & 0o077 == 0, "{e}: {:o}", m.permissions().mode());
        }
        f.instantiate("plant", false).unwrap();
    }
    let names: std::collections::BTreeSet<_> = fmus.iter().map(|f| f.unpacked.clone()).collect();
    assert_eq!(names.len(), 4, "four different directories");
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "the victim's file", "the victim is unchanged");
    for d in &planted {
        assert_eq!(listing(d), ["binaries", "modelDescription.xml"].map(std::ffi::OsString::from), "{} unchanged", d.display());
        assert_eq!(std::fs::read_link(d.join("modelDescription.xml")).unwrap(), victim);
        assert_eq!(listing(&d.join("binaries/linux64")), [std::ffi::OsString::from("DualArmDynamics.so")]);
    }
    let unpacked: Vec<_> = fmus.iter().map(|f| f.unpacked.clone()).collect();
    drop(fmus);
    for u in &unpacked {
        assert!(!u.exists(), "{} removed on drop", u.display());
    }
    for d in &planted {
        std::fs::remove_dir_all(d).unwrap();
    }
    // Fmu::open refuses an existing directory (and so any planted one).
    std::fs::create_dir_all(dir.join("exists")).unwrap();
    let e = Fmu::open(&plant_fmu(), &dir.join("exists")).err().unwrap();
    assert!(e.contains("already exists"), "{e}");
}

fn libc_geteuid() -> u32 {
    extern "C" {
        fn geteuid() -> u32;
    }
    // SAFETY: geteuid has no preconditions.
    unsafe { geteuid() }
}

#[test]
fn the_unpack_directory_is_removed_when_a_panic_unwinds() {
    let mut seen = None;
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let f = Fmu::open_temp(&plant_fmu()).unwrap();
        seen = Some(f.unpacked.clone());
        assert!(f.unpacked.join("modelDescription.xml").is_file());
        panic!("on purpose, with the FMU open");
    }));
    assert!(r.is_err());
    let d = seen.unwrap();
    assert!(!d.exists(), "{} removed by the unwinding", d.display());
    // A failing open removes its directory too (a bad modelDescription.xml).
    let p = with_model_description("bad-md", |xml| xml.replacen("<ModelVariables>", "<ModelVariables><Oops>", 1));
    let e = open_err(&p);
    assert!(e.contains("bad modelDescription"), "{e}");
    // Other tests of this process unpack at the same time: the failed open's directory is
    // recognised by its description's `<Oops>`.
    let left: Vec<_> = unpack_dirs_of_this_process()
        .into_iter()
        .filter(|d| std::fs::read_to_string(d.join("modelDescription.xml")).is_ok_and(|x| x.contains("<Oops>")))
        .collect();
    assert!(left.is_empty(), "left after the failed open: {left:?}");
}

fn unpack_dirs_of_this_process() -> Vec<std::path::PathBuf> {
    std::fs::read_dir(std::env::temp_dir())
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_str().and_then(hydroarm_fmi2_import::unpack::stale_name_pid) == Some(std::process::id()))
        .map(|e| e.path())
        .collect()
}

#[test]
fn leftovers_of_killed_runs_are_cleaned_only_when_safe() {
    use std::os::unix::fs::symlink;
    let tmp = std::env::temp_dir();
    // A pid that is not running: a child that has exited and been reaped.
    let mut child = std::process::Command::new("true").spawn().unwrap();
    let dead = child.id();
    child.wait().unwrap();
    let stale = tmp.join(format!("hydroarm-fmu-{dead}-abcdefghij01"));
    let locked = tmp.join(format!("hydroarm-fmu-{dead}-abcdefghij02"));
    let alive = tmp.join(format!("hydroarm-fmu-{}-abcdefghij03", std::process::id()));
    let wrong_pattern = tmp.join(format!("hydroarm-fmu-{dead}-abcdefghij4"));
    let link = tmp.join(format!("hydroarm-fmu-{dead}-abcdefghij05"));
    let target = scratch("stale-link-target");
    std::fs::write(target.join("keep"), "keep").unwrap();
    for d in [&stale, &locked, &alive, &wrong_pattern] {
        let _ = std::fs::remove_dir_all(d);
        std::fs::create_dir_all(d.join("binaries")).unwrap();
        std::fs::write(d.join("binaries/x.so"), "x").unwrap();
    }
    let _ = std::fs::remove_file(&link);
    symlink(&target, &link).unwrap();
    // A live owner holds the directory's flock (here: this process, through another handle).
    let held = std::fs::File::open(&locked).unwrap();
    extern "C" {
        fn flock(fd: i32, op: i32) -> i32;
    }
    use std::os::fd::AsRawFd;
    // SAFETY: a valid descriptor; LOCK_EX | LOCK_NB = 2 | 4.
    assert_eq!(unsafe { flock(held.as_raw_fd(), 2 | 4) }, 0);
    let removed = hydroarm_fmi2_import::unpack::clean_stale(&tmp);
    println!("removed {removed:?}");
    assert!(removed.contains(&stale) && !stale.exists());
    for d in [&locked, &alive, &wrong_pattern] {
        assert!(d.join("binaries/x.so").is_file(), "{} kept", d.display());
        std::fs::remove_dir_all(d).unwrap();
    }
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink() && target.join("keep").is_file(), "a link is neither followed nor removed");
    std::fs::remove_file(&link).unwrap();
    drop(held);
}
