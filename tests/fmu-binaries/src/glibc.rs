//! glibc symbol versions (`GLIBC_2.14`) as comparable numbers.

/// `GLIBC_2.3.4` -> `[2, 3, 4]`; `None` for other version names
/// (`GCC_3.0`, `GLIBC_PRIVATE`).
pub fn version(name: &str) -> Option<Vec<u32>> {
    name.strip_prefix("GLIBC_")?
        .split('.')
        .map(|p| p.parse().ok())
        .collect()
}

/// `"2.17"` -> `[2, 17]`.
pub fn parse(v: &str) -> Vec<u32> {
    v.split('.')
        .map(|p| p.parse().expect("a version"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn versions_compare_numerically() {
        assert_eq!(version("GLIBC_2.3.4"), Some(vec![2, 3, 4]));
        assert_eq!(version("GLIBC_PRIVATE"), None);
        assert_eq!(version("GCC_3.0"), None);
        assert!(version("GLIBC_2.14").unwrap() < parse("2.17"));
        assert!(version("GLIBC_2.3.4").unwrap() < version("GLIBC_2.14").unwrap());
        assert!(version("GLIBC_2.34").unwrap() > parse("2.17"));
    }
}
