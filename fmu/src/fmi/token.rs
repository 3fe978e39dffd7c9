//! GUIDs and instantiation tokens derived from the content of the generated
//! `modelDescription.xml`: a UUID version 5 (RFC 9562 §5.5, SHA-1 name
//! based) of the XML text written with an empty identifier. Any change to
//! what the XML says (a variable, a unit, a bound, the generator version)
//! changes the identifier, so an FMU packed from an older description is
//! refused at instantiation; an unchanged description keeps it.

use uuid::Uuid;

/// The namespace of this library's identifiers: UUID v5 of the URL-like
/// name `urn:eapf-fmu` in RFC 9562's URL namespace.
pub fn namespace() -> Uuid {
    Uuid::new_v5(&Uuid::NAMESPACE_URL, b"urn:eapf-fmu")
}

/// `{xxxxxxxx-xxxx-5xxx-xxxx-xxxxxxxxxxxx}` for `canonical` (the XML with an
/// empty identifier attribute).
pub fn derive(canonical: &str) -> String {
    format!(
        "{{{}}}",
        Uuid::new_v5(&namespace(), canonical.as_bytes()).hyphenated()
    )
}
