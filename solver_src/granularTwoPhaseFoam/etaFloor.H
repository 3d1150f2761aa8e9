// Floor on the bulk solid viscosity (cells only; wall laws keep their own)
if (etaMin.value() > 0)
{
    eta.primitiveFieldRef() = max(eta.primitiveField(), etaMin.value());
}
